# ice_to_dry: a low-to-high friction step: ice for the first 250 m, then dry.
# What it demonstrates: after the step the wheel can take four times the brake torque; a controller that
# is slow to build pressure back up wastes runway at high speed (the oracle shows the limit).
# Alternatives: move the step with --set runway.segments[1].from_m=400.
name: ice_to_dry
aircraft: ../models/aircraft/fighter_chute.yaml
model: reduced
initial: {speed_mps: 72}
runway:
  segments:
    - {from_m: 0,   condition: ice}
    - {from_m: 250, condition: dry}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
