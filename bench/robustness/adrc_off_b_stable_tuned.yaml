# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --stability-penalty 10 --stability-margin 0.001 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --both-tire-laws --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 41.4673)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 106.89825165847203
k2: 20.172270440473557
beta01: 385.14988924973198
beta02: 28056.731848425261
beta03: 2496.3572531867298
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: valve_model
