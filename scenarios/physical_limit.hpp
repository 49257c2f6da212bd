// The physical limit S_ideal of a landing roll (spec section 8): every braked wheel at the peak
// friction D of the runway under the aircraft, switching instantly, no wheel or actuator dynamics.
#pragma once

namespace lgsim {

struct Scenario;

struct PhysicalLimit {
  double stop_time_s = 0.0;
  double stop_distance_m = 0.0;
};

/// Integrates m v_dot = T0 - Fxa - Fs - n D(x) Fzm(mu = D) from v_start (at runway distance x_start and
/// time t_start) down to the stop speed max(end.speed_mps, anti_skid.off_speed_mps). Throws std::runtime_error if the aircraft cannot
/// reach the end speed within an hour (thrust above the maximum braking force).
[[nodiscard]] PhysicalLimit physicalLimit(const Scenario& scenario, double v_start_mps, double x_start_m = 0.0,
                                          double t_start_s = 0.0);

}  // namespace lgsim
