#include "models/ground_loads.hpp"

#include <sstream>
#include <stdexcept>

namespace lgsim {

double touchdownLiftSlope(const AircraftParams& ac, double speed_mps, double pitch_rad, double lift_fraction) {
  const double q_S = 0.5 * ac.air_density_kgpm3 * speed_mps * speed_mps * ac.aero.reference_area_m2;
  const double required_cy = lift_fraction * ac.weight_N() / q_S;
  if (required_cy == ac.aero.lift_coefficient) return 0.0;
  if (!(pitch_rad > 0.0) || required_cy < ac.aero.lift_coefficient) {
    std::ostringstream m;
    m << "a touchdown lift of " << lift_fraction << " of the weight at " << speed_mps << " m/s and " << pitch_rad
      << " rad needs Cy = " << required_cy << ": it must be reached nose-up from the ground-roll Cy = "
      << ac.aero.lift_coefficient;
    throw std::invalid_argument(m.str());
  }
  return (required_cy - ac.aero.lift_coefficient) / pitch_rad;
}

}  // namespace lgsim
