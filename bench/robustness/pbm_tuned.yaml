# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml --algorithm improved --particles 12 --iterations 10 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --both-tire-laws --controller pbm --robust-samples 8 --robust-seed 1000 --robust-combine mean (best fitness 5.14179)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: pbm
kp_Pa_per_mps: 827300.99254180666
kd_Pa_s_per_mps: 498.91293061514256
bias_drop_Pa_per_m: 6049232.0205627596
bias_creep_Pa_s: 2111457.4737457358
initial_bias_fraction: 0.5
