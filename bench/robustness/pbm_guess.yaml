# PD + PBM with the shipped first-guess gains (controller/pbm.hpp defaults)
type: pbm
kp_Pa_per_mps: 1.5e6
kd_Pa_s_per_mps: 2.0e4
bias_drop_Pa_per_m: 4.0e6
bias_creep_Pa_s: 4.0e6
initial_bias_fraction: 0.5
