#include "gear_dynamics/oleo_strut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void OleoStrutParams::validate() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  requireInRange("gas_preload", "Pa", gas_preload_Pa, 0.0, 1e9, true);
  requireInRange("piston_area", "m2", piston_area_m2, 0.0, 10.0, true);
  requireInRange("polytropic_exponent", "", polytropic_exponent, 1.0, 1.4);
  requireInRange("orifice_compression", "N_per_mps2", orifice_compression_N_per_mps2, 0.0, kInf);
  requireInRange("orifice_rebound", "N_per_mps2", orifice_rebound_N_per_mps2, 0.0, kInf);
  requireInRange("linear_damping", "Nspm", linear_damping_Nspm, 0.0, kInf);
  requireInRange("stroke_max", "m", stroke_max_m, 0.0, 5.0, true);
  // The gas must not be compressed to zero volume within the stroke.
  requireInRange("gas_volume", "m3", gas_volume_m3, piston_area_m2 * stroke_max_m, 100.0, true);
  requireInRange("end_stop_stiffness", "Npm", end_stop_stiffness_Npm, 0.0, kInf, true);
  requireInRange("end_stop_damping", "Nspm", end_stop_damping_Nspm, 0.0, kInf);
}

OleoStrutParams OleoStrutParams::lumped(double legs) const {
  OleoStrutParams o = *this;
  o.piston_area_m2 *= legs;
  o.gas_volume_m3 *= legs;
  o.orifice_compression_N_per_mps2 *= legs;
  o.orifice_rebound_N_per_mps2 *= legs;
  o.linear_damping_Nspm *= legs;
  o.end_stop_stiffness_Npm *= legs;
  o.end_stop_damping_Nspm *= legs;
  return o;
}

namespace {
// The gas law is singular at V0 - A s = 0; strokes beyond the compression stop are resisted by the
// stop spring, and the gas force is evaluated at most at the stop (the stop is far stiffer).
double gasStroke(const OleoStrutParams& p, double s) { return std::clamp(s, 0.0, p.stroke_max_m); }
}  // namespace

double oleoGasForce(const OleoStrutParams& p, double stroke_m) {
  const double s = gasStroke(p, stroke_m);
  const double V0 = p.gas_volume_m3;
  return p.gas_preload_Pa * p.piston_area_m2 * std::pow(V0 / (V0 - p.piston_area_m2 * s), p.polytropic_exponent);
}

OleoStrutForce calcOleoStrutForce(const OleoStrutParams& p, double s, double s_dot) {
  OleoStrutForce f;
  f.gas_N = oleoGasForce(p, s);
  const double c_q = s_dot >= 0.0 ? p.orifice_compression_N_per_mps2 : p.orifice_rebound_N_per_mps2;
  f.damping_N = c_q * s_dot * std::abs(s_dot) + p.linear_damping_Nspm * s_dot;
  f.fluid_N = std::max(f.gas_N + f.damping_N, 0.0);
  // The power the fluid dissipates: what it takes out beyond the gas spring's conservative work.
  double dissipated = (f.fluid_N - f.gas_N) * s_dot;

  // End stops (spec 10): a penalty spring-damper beyond the travel.
  if (s > p.stroke_max_m) {
    const double d = s - p.stroke_max_m;
    const double spring = p.end_stop_stiffness_Npm * d;
    f.end_stop_N = std::max(spring + p.end_stop_damping_Nspm * s_dot, 0.0);  // only pushes
    dissipated += (f.end_stop_N - spring) * s_dot;
  } else if (s < 0.0) {
    const double spring = p.end_stop_stiffness_Npm * s;  // negative: pulls the strut back in
    f.end_stop_N = std::min(spring + p.end_stop_damping_Nspm * s_dot, 0.0);  // only pulls
    dissipated += (f.end_stop_N - spring) * s_dot;
  }
  // Beyond the compression stop the gas force is frozen at the stop (see gasStroke); its potential
  // energy follows the same rule, so the conservative split stays exact.
  f.total_N = f.fluid_N + f.end_stop_N;
  f.dissipated_W = dissipated;
  return f;
}

double oleoStrutPotentialEnergy(const OleoStrutParams& p, double stroke_m) {
  const double n = p.polytropic_exponent;
  const double V0 = p.gas_volume_m3;
  const double A = p.piston_area_m2;
  const double s = gasStroke(p, stroke_m);
  double gas;
  if (std::abs(n - 1.0) < 1e-12) {
    gas = p.gas_preload_Pa * V0 * std::log(V0 / (V0 - A * s));  // isothermal limit
  } else {
    gas = p.gas_preload_Pa * std::pow(V0, n) / (n - 1.0) * (std::pow(V0 - A * s, 1.0 - n) - std::pow(V0, 1.0 - n));
  }
  // Outside [0, stroke] the gas force is held at its value at the nearest stop (gasStroke), so its
  // energy grows linearly there.
  gas += oleoGasForce(p, stroke_m) * (stroke_m - s);
  double stop = 0.0;
  if (stroke_m > p.stroke_max_m) stop = 0.5 * p.end_stop_stiffness_Npm * std::pow(stroke_m - p.stroke_max_m, 2);
  if (stroke_m < 0.0) stop = 0.5 * p.end_stop_stiffness_Npm * stroke_m * stroke_m;
  return gas + stop;
}

double oleoStaticStroke(const OleoStrutParams& p, double force_N) {
  const double F0 = p.gas_preload_Pa * p.piston_area_m2;
  if (force_N <= F0) return 0.0;
  return p.gas_volume_m3 / p.piston_area_m2 * (1.0 - std::pow(F0 / force_N, 1.0 / p.polytropic_exponent));
}

double oleoHangingStroke(const OleoStrutParams& p) { return -oleoGasForce(p, 0.0) / p.end_stop_stiffness_Npm; }

}  // namespace lgsim
