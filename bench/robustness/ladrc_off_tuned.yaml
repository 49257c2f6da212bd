# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --both-tire-laws --controller linear_adrc --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 58.3878)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: ladrc
observer_bandwidth_radps: 510.62828495340921
controller_bandwidth_radps: 8.0485816117547948
b0_mode: scheduled
b0_speed_mps: 40
eso_feed: valve_model
