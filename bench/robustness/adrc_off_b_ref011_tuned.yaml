# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --stability-penalty 0 --stability-margin 0.01 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --set controller.slip_ref=0.11 --both-tire-laws --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 28.52)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 382.01316513577353
k2: 28.628491237666999
beta01: 130.85422551967582
beta02: 10146.651539146716
beta03: 4758.5585466524444
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: valve_model
