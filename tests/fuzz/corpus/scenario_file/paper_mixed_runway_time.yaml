# paper_mixed_runway_time: the paper's literal mixed runway, switching by time (Xu et al. 2022, section 5).
# What it demonstrates: dry until 10 s, wet until 20 s, then ice. With fighter_chute a dry rollout lasts
# about 11 s, so the aircraft is nearly stopped at the first switch (spec 9): this layout is kept for
# comparison with the paper; paper_mixed_runway.yaml lays the same surfaces out by distance.
name: paper_mixed_runway_time
aircraft: ../models/aircraft/fighter_chute.yaml
model: reduced
initial: {speed_mps: 72}
runway:
  segments:
    - {from_s: 0,  condition: dry}
    - {from_s: 10, condition: wet}
    - {from_s: 20, condition: ice}
brakes: {pilot_pressure_MPa: 10}
anti_skid: {off_speed_mps: 7}
controller: {type: oracle, sample_time_s: 0.001, slip_ref: 0.10}
chute: {deploy_time_s: 0}
end: {speed_mps: 7, time_max_s: 120}
output: {sample_time_s: 0.01}
