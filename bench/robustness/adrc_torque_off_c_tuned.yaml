# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --set controller.eso_feed=measured_pressure --both-tire-laws --controller adrc_torque --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 23.0221)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: adrc_torque
k1: 57.089526309820343
k2: 0.48092459902000406
beta01: 672.08834594174971
beta02: 39903.211340382986
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
eso_feed: measured_pressure
