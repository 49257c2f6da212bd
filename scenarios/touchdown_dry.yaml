# touchdown_dry: the multibody model's touchdown on a dry runway at the 14 CFR 25.473 sink rate.
# What it demonstrates: the main gear touches first at 6 deg nose-up and 3.05 m/s sink; the locked-still
# main wheels spin up (spin-up drag, summary key spin_up_drag_peak_N), the struts stroke without
# bottoming (strut_stroke_peak_m), the nose derotates onto its gear; the anti-skid's touchdown
# protection keeps the brakes off until the wheels have spun up, then the oracle brakes.
# Strategy: the multibody models only (the reduced model has no touchdown: it starts on the ground); --set
# model=multibody3d runs it on the 3D model, which reproduces the planar one (lgsim validate's 3D check).
# Alternatives: --set initial.sink_rate_mps=1.5 for a gentle landing; touchdown_mixed.yaml.
name: touchdown_dry
aircraft: ../models/aircraft/fighter_chute.yaml
model: multibody
# lift_fraction: the lift at the touchdown speed and pitch as a fraction of the weight (14 CFR 25.473 assesses
# the limit sink rate with lift not exceeding weight); the multibody airframe element derives its nose-up lift
# slope from it, Cy(theta) = Cy + dCy/dtheta max(theta, 0) (about 11 /rad here), so that the ground-roll Cy
# is back once the nose is down. With about the ground-roll lift alone (lift_fraction 0.1781) the main strut bottoms.
initial: {speed_mps: 72, start: touchdown, sink_rate_mps: 3.05, pitch_deg: 6, height_m: 0.05, lift_fraction: 1.0}
runway:
  segments:
    - {from_m: 0, condition: dry}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
