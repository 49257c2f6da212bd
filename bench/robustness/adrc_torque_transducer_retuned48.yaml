# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --set controller.eso_feed=measured_pressure --set controller.wheel_radius_m=0.358 --set controller.slip_ref_taper_speed_mps=10 --set controller.release_innovation_radps=1.0 --set controller.release_innovation_slip=0.01 --both-tire-laws --controller adrc_torque --robust-samples 48 --robust-seed 1000 --robust-combine mean (best fitness 7.7119)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: adrc_torque
k1: 24.628684025734113
k2: 0.21910626722071214
beta01: 1062.5349425907968
beta02: 2633.9732853883315
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
eso_feed: measured_pressure
release_innovation_radps: 1
release_innovation_slip: 0.01
slip_ref_taper_speed_mps: 10
wheel_radius_m: 0.35799999999999998
