#include "gear_dynamics/pilot_steering.hpp"

#include <algorithm>
#include <stdexcept>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void PilotSteeringParams::validate() const {
  requireInRange("lateral_gain", "rad_per_m", lateral_gain_rad_per_m, 0.0, 10.0);
  requireInRange("heading_gain", "", heading_gain, 0.0, 100.0);
  requireInRange("yaw_rate_gain", "s", yaw_rate_gain_s, 0.0, 100.0);
  requireInRange("max_angle", "rad", max_angle_rad, 0.0, std::numbers::pi / 2.0, true, true);
  requireInRange("max_rate", "radps", max_rate_radps, 0.0, 100.0, true);
}

double pilotSteeringCommand(const PilotSteeringParams& p, const PilotSteeringMeasurement& m) {
  return -(p.lateral_gain_rad_per_m * m.lateral_deviation_m + p.heading_gain * m.heading_rad +
           p.yaw_rate_gain_s * m.yaw_rate_radps);
}

double pilotSteeringAngle(const PilotSteeringParams& p, double previous_angle_rad, const PilotSteeringMeasurement& m,
                          double dt_s) {
  if (!(dt_s >= 0.0)) throw std::invalid_argument("pilotSteeringAngle: dt must be >= 0");
  const double step = p.max_rate_radps * dt_s;
  const double rate_limited =
      previous_angle_rad + std::clamp(pilotSteeringCommand(p, m) - previous_angle_rad, -step, step);
  return std::clamp(rate_limited, -p.max_angle_rad, p.max_angle_rad);
}

}  // namespace lgsim
