# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml --algorithm improved --particles 12 --iterations 10 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --both-tire-laws --controller pid --robust-samples 8 --robust-seed 1000 --robust-combine mean (best fitness 4.06331)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: pid
kp_Pa: 13038521.003248202
ki_Pa_per_s: 262397243.44880608
kd_Pa_s: 92.443995455792191
