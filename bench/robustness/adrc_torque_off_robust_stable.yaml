# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --stability-penalty 10 --stability-margin 0.002 --stability-valve-corners --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --both-tire-laws --controller adrc_torque --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 23.2526)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: adrc_torque
k1: 10.330362320886907
k2: 0.17130734356993207
beta01: 630.38256583746318
beta02: 43565.816204863797
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
eso_feed: valve_model
