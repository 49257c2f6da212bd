# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml --algorithm improved --particles 12 --iterations 10 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --stability-penalty 0 --stability-margin 0.01 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set controller.eso_feed=valve_model --both-tire-laws --robust-samples 8 --robust-seed 1000 --robust-combine mean (best fitness 3.36809)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 1007.7949287591451
k2: 32.206637091907936
beta01: 526.45384989272998
beta02: 59806.605589421153
beta03: 6619.1364170095039
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: valve_model
