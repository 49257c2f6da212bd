# tuned by: lgsim tune scenarios/paper_mixed_runway.yaml --preset default --scenarios scenarios/ice_to_dry.yaml scenarios/wet.yaml scenarios/paper_mixed_runway_time.yaml --algorithm improved --particles 30 --iterations 20 --seed 1 --fitness iae --combine sum --skid-penalty 1 --lock-penalty 10 --recovery-penalty 10 --set anti_skid.off_speed_mps=4 --set end.speed_mps=4 --set anti_skid.locked_wheel_protection=false --both-tire-laws --controller pid --robust-samples 16 --robust-seed 1000 --robust-combine mean (best fitness 26.4129)
# controller file (lgsim run --controller-file, lgsim robustness --controller-file)
type: pid
kp_Pa: 10272121.593589598
ki_Pa_per_s: 397484782.29127097
kd_Pa_s: 813.17435418699279
