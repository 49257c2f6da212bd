# PID with the shipped first-guess gains (controller/pid.hpp defaults)
type: pid
kp_Pa: 2.0e7
ki_Pa_per_s: 4.0e8
kd_Pa_s: 2.0e4
