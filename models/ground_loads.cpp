#include "models/ground_loads.hpp"

#include <sstream>
#include <stdexcept>

namespace lgsim {

AirframeForces airframeForces(const AircraftParams& ac, double speed_mps, bool chute_out) {
  const double q = 0.5 * ac.air_density_kgpm3 * speed_mps * speed_mps;  // dynamic pressure [Pa]
  AirframeForces f;
  f.drag_N = q * ac.aero.drag_coefficient * ac.aero.reference_area_m2;
  f.lift_N = q * ac.aero.lift_coefficient * ac.aero.reference_area_m2;
  f.chute_N = chute_out ? q * ac.chute.drag_coefficient * ac.chute.area_m2 : 0.0;
  f.thrust_N = ac.thrust.at_rest_N + ac.thrust.slope_N_per_mps * speed_mps;
  return f;
}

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

GearLoads quasiStaticGearLoads(const AircraftParams& ac, const AirframeForces& f, double mu_main) {
  const double a = ac.geometry.main_gear_aft_m;
  const double b = ac.geometry.nose_gear_ahead_m;
  const double supported = ac.weight_N() - f.lift_N;
  // Moments about the nose contact: the main gear carries the weight's lever b, the chute's pull hs above
  // the CG lifts the nose (adds to the mains), thrust ht above the CG pushes the nose down, and the main
  // tires' braking friction mu Fzm acting hc below the CG transfers load forward.
  const double n_fzm = (supported * b + f.chute_N * ac.geometry.chute_line_above_cg_m - f.thrust_N * ac.geometry.thrust_line_above_cg_m) /
                       (a + b + mu_main * ac.geometry.cg_height_m);
  GearLoads loads;
  loads.main_per_wheel_N = n_fzm / ac.braked_wheels;
  loads.nose_N = supported - n_fzm;
  return loads;
}

double longitudinalAcceleration(const AircraftParams& ac, const AirframeForces& f, double mu_main,
                                double main_load_per_wheel_N) {
  return (f.thrust_N - f.drag_N - f.chute_N - ac.braked_wheels * mu_main * main_load_per_wheel_N) / ac.mass_kg;
}

}  // namespace lgsim
