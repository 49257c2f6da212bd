# The ADRC with the brake torque as its input (adrc_torque) for spec 11's robustness set: feed (c), the measured brake
# pressure, and settings measured over the 500 multibody landings (README, "The transducer's set";
# bench/robustness/multibody_500_adrc_torque_transducer.md):
#   wheel_radius_m 0.358: the multibody tire's effective rolling radius (0.354-0.363 m), the anti-skid's
#     calibration of r, so that the slip read is the tire's (with r = 0.35 it brakes at about 0.07 on dry); a
#     departure from spec 10's sensor (r = 0.35 m), fixed, the same in every sample;
#   slip_ref_taper_speed_mps 10: the reference falls to half at 5 m/s, where the read slip's noise r sigma / v
#     reaches 0.014;
#   release_innovation_radps 1.0 with release_innovation_slip 0.01: a full release while the wheel is both 1 rad/s and
#     0.01 slip below the observer's prediction (a friction step's signature).
#   k2 0.3 (the tuning's 0.481): the derivative gain lowered, which ends a limit cycle on ice at low speed with a
#     slow plant valve and a high torque gain (locks at 5-7 m/s); measured on the 500 landings of seeds 1 and 2.
# The other gains (k1, beta01, beta02 ... eso_feed) are the tuning run's below; the five settings were not in that
# tuning.
# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --set controller.eso_feed=measured_pressure --both-tire-laws --controller adrc_torque --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 23.0221)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: adrc_torque
k1: 57.089526309820343
k2: 0.3
beta01: 672.08834594174971
beta02: 39903.211340382986
r0: 100
h0_s: 0.001
delta: 0.01
alpha1: 0.75
alpha2: 1.5
eso_feed: measured_pressure
wheel_radius_m: 0.358
slip_ref_taper_speed_mps: 10
release_innovation_radps: 1.0
release_innovation_slip: 0.01
