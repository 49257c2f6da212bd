# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml --algorithm improved --particles 12 --iterations 10 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --both-tire-laws --controller linear_adrc --robust-samples 8 --robust-seed 1000 --robust-combine mean (best fitness 26.8075)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: ladrc
observer_bandwidth_radps: 136.55893576730375
controller_bandwidth_radps: 34.194838758646533
b0_mode: scheduled
b0_speed_mps: 40
eso_feed: valve_model
