#include "gear_dynamics/tire_radial.hpp"

#include <limits>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void TireParams::validate() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  requireInRange("free_radius", "m", free_radius_m, 0.0, 5.0, true);
  requireInRange("stiffness", "Npm", stiffness_Npm, 0.0, kInf, true);
  requireInRange("damping", "Nspm", damping_Nspm, 0.0, kInf);
  requireInRange("relaxation_length", "m", relaxation_length_m, 0.0, 10.0, true);
  requireInRange("relaxation_blend_speed", "mps", relaxation_blend_speed_mps, 0.0, 50.0);
  requireInRange("sliding_relaxation_share_min", "", sliding_relaxation_share_min, 0.01, 1.0);
  requireInRange("carcass_damping_time", "s", carcass_damping_time_s, 0.0, 0.05);
}

}  // namespace lgsim
