# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --both-tire-laws --controller pbm --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 26.8832)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: pbm
kp_Pa_per_mps: 1290039.635952848
kd_Pa_s_per_mps: 7780.1934964397406
bias_drop_Pa_per_m: 6061810.7121252939
bias_creep_Pa_s: 5138500.00171893
initial_bias_fraction: 0.5
