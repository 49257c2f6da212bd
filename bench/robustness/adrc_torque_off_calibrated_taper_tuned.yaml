# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --set controller.wheel_radius_m=0.358 --set controller.slip_ref_taper_speed_mps=10 --both-tire-laws --controller adrc_torque --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 25.927)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: adrc_torque
k1: 12.599113294892362
k2: 0.80520028406579003
beta01: 1517.1883063282444
beta02: 20415.682700560257
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
eso_feed: valve_model
slip_ref_taper_speed_mps: 10
wheel_radius_m: 0.358
