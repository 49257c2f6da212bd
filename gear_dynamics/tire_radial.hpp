// Tire parameters and the radial (vertical) tire force: a spring-damper against the runway plane that only pushes.
// Reference: spec section 1 (tire free radius, vertical stiffness and damping), section 2 (relaxation length)
// and section 10 (the tire's radial force is clamped >= 0: no adhesion to the runway).
#pragma once

#include <algorithm>

#include "gear_dynamics/tire_slip.hpp"

namespace lgsim {

/// One tire (or, lumped, several in parallel).
struct TireParams {
  double free_radius_m = 0.0;        ///< R0: unloaded tire radius [m], > 0
  double stiffness_Npm = 0.0;        ///< k_t: radial stiffness [N/m], > 0
  double damping_Nspm = 0.0;         ///< c_t: radial damping [N s/m], >= 0
  double relaxation_length_m = 0.25; ///< sigma: longitudinal relaxation length (spec 2) [m], > 0
  /// v_b: below it the friction is handed from the relaxed to the kinematic slip, fully kinematic at
  /// v_b / 2 (tire_slip.hpp, relaxedSlipWeight) [m/s], in [0, 50]; 0 keeps the relaxed slip at every speed
  double relaxation_blend_speed_mps = 12.0;
  /// floor of the relaxation length's share left to a sliding tire (tire_slip.hpp, slidingRelaxationShare, M3a) [-],
  /// in [0.01, 1]; default 0.1 (kDefaultSlidingShareMin says why); 1 keeps sigma constant at every slip (spec 2)
  double sliding_relaxation_share_min = kDefaultSlidingShareMin;
  /// tau_c: carcass damping over carcass stiffness, damping the wheel-tire spin oscillation (tire_slip.hpp,
  /// relaxedTireSlip, M3c) [s], in [0, 0.05]; default 5 ms (kDefaultCarcassDampingTime_s says why); 0: spec 2's (M3)
  double carcass_damping_time_s = kDefaultCarcassDampingTime_s;
  /// The relaxation tire's slip law with this tire's parameters.
  [[nodiscard]] RelaxedSlipLaw relaxedSlipLaw() const {
    return {relaxation_length_m, relaxation_blend_speed_mps, sliding_relaxation_share_min, carcass_damping_time_s};
  }

  /// Throws FieldRangeError naming the field.
  void validate() const;
  /// Throws FieldRangeError (stiffness) when the tire's static deflection under `static_load_N` would exceed half
  /// its free radius: aircraft tires are rated at 32-35 % deflection; at half the radius the rim is near the runway.
  void requireCarries(double static_load_N) const;
  /// `legs` identical tires in parallel: stiffness and damping scale, radius and relaxation length do not.
  [[nodiscard]] TireParams lumped(double legs) const {
    TireParams t = *this;
    t.stiffness_Npm *= legs;
    t.damping_Nspm *= legs;
    return t;
  }
};

struct TireRadialForce {
  double deflection_m = 0.0;  ///< delta = R0 - h (h: hub height above the runway), 0 off the ground
  double load_N = 0.0;        ///< Fz = max(k_t delta + c_t delta_dot, 0) on the ground, else 0
  double dissipated_W = 0.0;  ///< power taken out beyond the spring's potential energy, >= 0
};

/// @param hub_height_m       h: hub height above the runway plane [m]
/// @param hub_vertical_rate_mps h_dot: hub velocity normal to the runway, up positive [m/s]
[[nodiscard]] inline TireRadialForce calcTireRadialForce(const TireParams& p, double hub_height_m,
                                                         double hub_vertical_rate_mps) {
  TireRadialForce f;
  const double delta = p.free_radius_m - hub_height_m;
  if (delta <= 0.0) return f;
  const double delta_dot = -hub_vertical_rate_mps;
  const double spring = p.stiffness_Npm * delta;
  f.deflection_m = delta;
  f.load_N = std::max(spring + p.damping_Nspm * delta_dot, 0.0);
  f.dissipated_W = (f.load_N - spring) * delta_dot;
  return f;
}

/// 1/2 k_t delta^2 on the ground, 0 off it [J].
[[nodiscard]] inline double tireRadialPotentialEnergy(const TireParams& p, double hub_height_m) {
  const double delta = std::max(p.free_radius_m - hub_height_m, 0.0);
  return 0.5 * p.stiffness_Npm * delta * delta;
}

}  // namespace lgsim
