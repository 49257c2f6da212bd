# controller/gains/adrc_default.yaml with the ESO fed the measured pressure (c)
# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml --algorithm improved --particles 30 --iterations 30 --seed 1 --fitness iae --combine sum --bounds wide --compensation canonical --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --both-tire-laws (best fitness 0.155292)
# ADRC gains (lgsim, controller type adrc); k1, k2 are in the canonical compensation form.
k1: 1470.44033
k2: 33.03300291
beta01: 402.4483835
beta02: 49924.9915
beta03: 320734.8638
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
b0_mode: scheduled
b0_speed_mps: 40
compensation: canonical
eso_feed: measured_pressure
