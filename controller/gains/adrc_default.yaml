# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --scenarios scenarios/ice_to_dry.yaml --algorithm improved --particles 30 --iterations 30 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 (best fitness 0.0678779)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 2507.016761
k2: 32.81601586
beta01: 598.9818216
beta02: 91028.96115
beta03: 6004.263931
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: valve_model
