# touchdown_mixed: the multibody model's touchdown onto the paper's mixed runway (dry, wet from 300 m,
# ice from 450 m; spec 9).
# What it demonstrates: a touchdown transient (spin-up, strut stroke, derotation) followed by braking
# across two high-to-low friction switches, with pitch and strut motion under the load transfer.
# Strategy: the multibody models only (--set model=multibody3d for the 3D one); the oracle brakes once touchdown
# protection has armed.
# Alternatives: --set controller.type=adrc to see a real controller through the same roll; touchdown_dry.yaml.
name: touchdown_mixed
aircraft: ../models/aircraft/fighter_chute.yaml
model: multibody
# lift_fraction: the lift at the touchdown speed and pitch as a fraction of the weight (14 CFR 25.473 assesses
# the limit sink rate with lift not exceeding weight); the multibody airframe element derives its nose-up lift
# slope from it, Cy(theta) = Cy + dCy/dtheta max(theta, 0) (about 11 /rad here), so that the ground-roll Cy
# is back once the nose is down. With about the ground-roll lift alone (lift_fraction 0.1781) the main strut bottoms.
initial: {speed_mps: 72, start: touchdown, sink_rate_mps: 3.05, pitch_deg: 6, height_m: 0.05, lift_fraction: 1.0}
runway:
  segments:
    - {from_m: 0,   condition: dry}
    - {from_m: 300, condition: wet}
    - {from_m: 450, condition: ice}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
