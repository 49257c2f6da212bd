#include "gear_dynamics/tire_lateral.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gear_dynamics/param_check.hpp"
#include "gear_dynamics/tire_slip.hpp"

namespace lgsim {

void LateralPacejkaParams::validate() const {
  requireInRange("B_y", "per_rad", B_y_per_rad, 0.0, 1000.0, true);
  // C_y <= 2 keeps the pure lateral curve's peak at a slip angle below 90 deg and its value at a sideways slide
  // (alpha -> 90 deg, atan -> pi/2) at D sin(C_y pi/2) >= 0: a sliding tire never pushes the wrong way.
  requireInRange("C_y", "", C_y, 0.0, 2.0, true, false, "C_y > 2 would reverse the side force of a sideways slide");
  requireInRange("relaxation_length", "m", relaxation_length_m, 0.0, 10.0);
}

double lateralMu(const LateralPacejkaParams& lateral, double peak_D, double x) {
  // The longitudinal magic formula's shape with the lateral B_y, C_y (PacejkaCoefficients::mu is the one formula).
  return PacejkaCoefficients{lateral.B_y_per_rad, lateral.C_y, peak_D}.mu(x);
}

double slipAngle(double v_lateral_mps, double v_heading_mps) {
  return std::atan2(v_lateral_mps, std::max(std::abs(v_heading_mps), kSlipSpeedFloor_mps));
}

double relaxedSlipAngleRate(double alpha_relaxed, double alpha, double v_heading_mps, double relaxation_length_m) {
  if (!(relaxation_length_m > 0.0))
    throw std::invalid_argument("relaxedSlipAngleRate: sigma_y must be > 0 (with 0 the slip angle is used as is)");
  return std::max(std::abs(v_heading_mps), kSlipSpeedFloor_mps) * (alpha - alpha_relaxed) / relaxation_length_m;
}

CombinedSlipForce combinedSlipForce(double lambda, double tan_alpha, double Fz_N, const PacejkaCoefficients& longitudinal,
                                    const LateralPacejkaParams& lateral) {
  const double s = std::hypot(lambda, tan_alpha);
  CombinedSlipForce f;
  // mu(s) / s for each curve; below 1e-9 its limit mu'(0) = D C B (the relative error of the limit is O(s^2)).
  constexpr double kSmallSlip = 1e-9;
  double mu_x_over_s = 0.0, mu_y_over_s = 0.0;
  if (s < kSmallSlip) {
    mu_x_over_s = longitudinal.D * longitudinal.C * longitudinal.B;
    mu_y_over_s = longitudinal.D * lateral.C_y * lateral.B_y_per_rad;
  } else {
    // max(0, mu(s)), a departure from spec 12 (docs/model.md section 15): with C > 2 (wet, ice) the longitudinal
    // curve turns negative above s = tan(pi / C) / B (2.11 on ice, 8.15 on wet), which s reaches at large slip angles;
    // a sliding tire's friction opposes the slide and never turns into drive, so a curve is held at 0 past there.
    mu_x_over_s = std::max(0.0, longitudinal.mu(s)) / s;
    mu_y_over_s = std::max(0.0, lateralMu(lateral, longitudinal.D, s)) / s;
  }
  f.Fx_N = -Fz_N * mu_x_over_s * lambda;
  f.Fy_N = -Fz_N * mu_y_over_s * tan_alpha;
  return f;
}

}  // namespace lgsim
