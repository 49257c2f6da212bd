# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml --algorithm improved --particles 12 --iterations 10 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --both-tire-laws --robust-samples 8 --robust-seed 1000 --robust-combine mean (best fitness 23.2034)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 149.34486855622265
k2: 33.472235666582513
beta01: 812.85037673462011
beta02: 43223.760273527303
beta03: 118213.65669761848
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: valve_model
