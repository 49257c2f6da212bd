#include "gear_dynamics/wheel_brake.hpp"

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void WheelParams::validate() const {
  requireInRange("rolling_radius", "m", rolling_radius_m, 0.0, 5.0, true);
  // The floor is physical, and it keeps the spin equation integrable: a light aircraft's wheel, tire and brake
  // are about 0.1-0.5 kg m^2; below 0.01 kg m^2 the wheel's spin time constant J v / (dmu/dslip Fz r^2)
  // (Eq. 4 linearised) falls below a microsecond at the end speed (docs/model.md section 2.4).
  requireInRange("spin_inertia", "kgm2", spin_inertia_kgm2, 0.01, 1e4, false, false,
                 "an aircraft wheel with its tire and brake has at least about 0.1 kg m^2 (a light aircraft's); below "
                 "0.01 kg m^2 the wheel's spin would settle in microseconds, too stiff to integrate");
  requireInRange("bearing_damping", "Nms", bearing_damping_Nms, 0.0, 1e4);
}

}  // namespace lgsim
