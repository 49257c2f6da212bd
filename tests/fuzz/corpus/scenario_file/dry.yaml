# dry: a uniform dry runway from 72 m/s.
# What it demonstrates: steady braking at one friction level; the oracle's stop distance is the
# reference for this runway (physical limit, spec 8). Try --set controller.type=none to see what
# the pilot's full pressure does without anti-skid.
name: dry
aircraft: ../models/aircraft/fighter_chute.yaml
model: reduced
initial: {speed_mps: 72}
runway:
  segments:
    - {from_m: 0, condition: dry}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
