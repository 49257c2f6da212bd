# touchdown_dry: the multibody model's touchdown on a dry runway at the 14 CFR 25.473 sink rate.
# What it demonstrates: the main gear touches first at 6 deg nose-up and 3.05 m/s sink; the locked-still
# main wheels spin up (spin-up drag, summary key spin_up_drag_peak_N), the struts stroke without
# bottoming (strut_stroke_peak_m), the nose derotates onto its gear; the anti-skid's touchdown
# protection keeps the brakes off until the wheels have spun up, then the oracle brakes.
# Strategy: model multibody only (the reduced model has no touchdown: it starts on the ground).
# Alternatives: --set initial.sink_rate_mps=1.5 for a gentle landing; touchdown_mixed.yaml.
name: touchdown_dry
aircraft: ../models/aircraft/fighter_chute.yaml
model: multibody
initial: {speed_mps: 72, start: touchdown, sink_rate_mps: 3.05, pitch_deg: 6, height_m: 0.05}
runway:
  segments:
    - {from_m: 0, condition: dry}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
