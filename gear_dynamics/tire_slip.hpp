// Longitudinal slip of a braked tire and its relaxation-length transient.
// Reference: spec section 2 (Eq. 9 of the paper, tire transient) and section 10 (slip convention).
#pragma once

#include <algorithm>
#include <cmath>

namespace lgsim {

/// Below this hub speed the slip denominator is held at this value [m/s] (spec 10), so the slip of
/// a wheel at rest is the finite (v - omega R) / 1 m/s rather than 0/0. This is the regularisation
/// of the v -> 0 singularity asked for in spec 2.
inline constexpr double kSlipSpeedFloor_mps = 1.0;

/// Kinematic slip lambda = (v - omega R) / max(|v|, 1 m/s) [-]; positive when braking.
/// @param hub_speed_mps   v: hub velocity along the runway [m/s]
/// @param wheel_omega_radps omega: wheel spin rate, positive rolling forward [rad/s]
/// @param radius_m        R: rolling (loaded) radius [m]
[[nodiscard]] inline double kinematicSlip(double hub_speed_mps, double wheel_omega_radps, double radius_m) {
  return (hub_speed_mps - wheel_omega_radps * radius_m) / std::max(std::abs(hub_speed_mps), kSlipSpeedFloor_mps);
}

/// Rate of the relaxed slip state kappa: sigma kappa_dot + |v| kappa = v - omega R (spec 2).
/// Written with the same speed floor as the kinematic slip, so that kappa settles on the kinematic slip
/// at every speed: kappa_dot = (v - omega R - max(|v|, 1) kappa) / sigma.
[[nodiscard]] inline double relaxedSlipRate(double kappa, double hub_speed_mps, double wheel_omega_radps,
                                            double radius_m, double relaxation_length_m) {
  return (hub_speed_mps - wheel_omega_radps * radius_m -
          std::max(std::abs(hub_speed_mps), kSlipSpeedFloor_mps) * kappa) /
         relaxation_length_m;
}

}  // namespace lgsim
