#include "gear_dynamics/wheel_brake.hpp"

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void WheelParams::validate() const {
  requireInRange("rolling_radius", "m", rolling_radius_m, 0.0, 5.0, true);
  requireInRange("spin_inertia", "kgm2", spin_inertia_kgm2, 0.0, 1e4, true);
  requireInRange("bearing_damping", "Nms", bearing_damping_Nms, 0.0, 1e4);
}

}  // namespace lgsim
