# paper_mixed_runway: the paper's mixed runway (Xu et al. 2022, section 5), laid out by distance.
# What it demonstrates: braking across dry -> wet -> ice, two high-to-low friction switches where an
# anti-skid must release within milliseconds to avoid a deep skid (spec 4, 9).
# Layout: dry from 0 m, wet from 300 m, ice from 450 m (the oracle crosses them near 5.5 s and 10.6 s).
# Alternatives: paper_mixed_runway_time.yaml switches at 10 s and 20 s, the paper's literal layout.
name: paper_mixed_runway
aircraft: ../models/aircraft/fighter_chute.yaml
model: reduced
initial: {speed_mps: 72}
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
