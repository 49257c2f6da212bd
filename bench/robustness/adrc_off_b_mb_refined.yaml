# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml scenarios/dry.yaml scenarios/ice.yaml --algorithm improved --particles 10 --iterations 8 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --stability-penalty 0 --stability-margin 0.01 --model multibody --set anti_skid.locked_wheel_protection=false --both-tire-laws --refine-around bench/robustness/adrc_off_b_tuned.yaml --refine-span 0.3 --robust-samples 8 --robust-seed 1000 --robust-combine mean (best fitness 14.1783)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 1999.4739677143452
k2: 21.417994115099077
beta01: 275.0560171445822
beta02: 42645.191545141039
beta03: 5563.520008715388
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: valve_model
