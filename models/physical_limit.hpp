// The physical limit S_ideal of a landing roll (spec section 8): every braked wheel at the peak
// friction D of the runway under the aircraft, switching instantly, no wheel or actuator dynamics.
#pragma once

#include "models/landing_setup.hpp"

namespace lgsim {

struct PhysicalLimit {
  double stop_time_s = 0.0;
  double stop_distance_m = 0.0;
};

/// Integrates m v_dot = T0 - Fxa - Fs - n D(x) Fzm(mu = D) from v_start (at runway distance x_start and
/// time t_start) down to `stop_speed` (spec 8: v_off, or the end speed if higher), with the setup's aircraft,
/// runway and chute. Throws InputError if the aircraft cannot reach the stop speed within an hour (thrust
/// above the maximum braking force).
[[nodiscard]] PhysicalLimit physicalLimit(const LandingSetup& setup, double stop_speed_mps, double v_start_mps,
                                          double x_start_m = 0.0, double t_start_s = 0.0);

}  // namespace lgsim
