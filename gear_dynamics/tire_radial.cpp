#include "gear_dynamics/tire_radial.hpp"

#include <limits>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void TireParams::validate() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  requireInRange("free_radius", "m", free_radius_m, 0.0, 5.0, true);
  // The floor is physical: a light aircraft's tire is about 1e5-3e5 N/m, an airliner's a few 1e6 N/m; below
  // 1e4 N/m a tire would be pressed flat by its share of any aircraft's weight (docs/model.md section 2.4).
  requireInRange("stiffness", "Npm", stiffness_Npm, 1e4, kInf, false, false,
                 "an aircraft tire is at least about 1e5 N/m (a light aircraft's); below 1e4 N/m it would be pressed "
                 "flat by its share of the aircraft's weight");
  requireInRange("damping", "Nspm", damping_Nspm, 0.0, kInf);
  requireInRange("relaxation_length", "m", relaxation_length_m, 0.0, 10.0, true);
  requireInRange("relaxation_blend_speed", "mps", relaxation_blend_speed_mps, 0.0, 50.0);
  requireInRange("sliding_relaxation_share_min", "", sliding_relaxation_share_min, 0.01, 1.0);
  requireInRange("carcass_damping_time", "s", carcass_damping_time_s, 0.0, 0.05);
}

void TireParams::requireCarries(double static_load_N) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  requireInRange("stiffness", "Npm", stiffness_Npm, 2.0 * static_load_N / free_radius_m, kInf, false, false,
                 "under its static load the tire would deflect by more than half its free radius (aircraft tires are "
                 "rated at about a third; docs/model.md section 2.4)");
}

}  // namespace lgsim
