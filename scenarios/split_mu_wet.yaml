# split_mu_wet: dry on the left of the centreline, wet on the right, from 72 m/s (spec 12).
# What it demonstrates: the yaw moment of unequal braking, milder than on split_mu (dry and ice). Each main wheel
# has its own anti-skid channel (anti_skid.channels: independent): the left wheel brakes on dry (mu up to 0.8), the right on wet (0.4), and the
# difference turns the aircraft toward the dry side; with the castering nose nothing but the tires resists it.
# Try --set anti_skid.channels=low_select (both wheels get the lower command: straight, but longer),
# --set anti_skid.channels=yaw_limited (the difference may only grow at anti_skid.yaw_limit_rate_MPa_per_s), or
# --set nose_steering.mode=pilot (the pilot steers the nose wheel against the yaw).
# Needs model: multibody3d; the planar models refuse a runway whose sides differ.
name: split_mu_wet
aircraft: ../models/aircraft/fighter_chute.yaml
model: multibody3d
initial: {speed_mps: 72}
runway:
  segments:
    - {from_m: 0, condition: dry, side: left}
    - {from_m: 0, condition: wet, side: right}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7, channels: independent}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
nose_steering: {mode: caster}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
