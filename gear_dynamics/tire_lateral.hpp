// The tire's lateral force and its combination with the longitudinal one: slip angle, lateral magic formula,
// lateral relaxation and the slip-vector method of combined slip.
// Reference: spec section 12, "Tire, each wheel" (the 3D model); the longitudinal law is spec 2 (pacejka.hpp),
// the slip and its speed floor spec 10 (tire_slip.hpp).
#pragma once

#include "gear_dynamics/pacejka.hpp"

namespace lgsim {

/// The lateral magic formula mu_y(alpha) = D sin(C_y atan(B_y alpha)) of spec 12. Its peak D is not here: it is the
/// runway segment's own (PacejkaCoefficients::D), so that a wet or icy segment lowers both directions alike.
struct LateralPacejkaParams {
  double B_y_per_rad = 8.0;          ///< B_y: lateral stiffness factor [1/rad], in (0, 1000]
  double C_y = 1.3;                  ///< C_y: lateral shape factor [-], in (0, 2]
  /// sigma_y: lateral relaxation length on the slip angle [m], >= 0 (0: no lateral relaxation, alpha used as is);
  /// spec 12: 0.5 m on a main wheel, 0.4 m on the nose wheel.
  double relaxation_length_m = 0.5;
  /// Throws FieldRangeError naming the field.
  void validate() const;
  bool operator==(const LateralPacejkaParams&) const = default;
};

/// mu_y(x) = D sin(C_y atan(B_y x)) with the runway's peak D [-]; odd in x. The combined-slip law evaluates it at the
/// slip vector's magnitude s, the pure lateral curve at alpha.
[[nodiscard]] double lateralMu(const LateralPacejkaParams& lateral, double peak_D, double x);

/// The slip angle alpha = atan2(v_lateral, max(|v_heading|, 1 m/s)) [rad] at the contact (spec 12): positive when the
/// contact slides toward the wheel's positive lateral axis. Below 1 m/s the heading speed is held at the floor the
/// longitudinal slip uses (kSlipSpeedFloor_mps, spec 10), so a wheel at rest has a finite angle, not atan2(0, 0)
/// jumping with the sign of a round-off; above it, it is exactly atan2(v_lateral, |v_heading|), in (-pi/2, pi/2).
/// @param v_lateral_mps  the contact's velocity along the wheel's lateral axis [m/s]
/// @param v_heading_mps  the hub's velocity along the wheel's heading [m/s]
[[nodiscard]] double slipAngle(double v_lateral_mps, double v_heading_mps);

/// The rate of the relaxed slip angle alpha_r [rad/s]: sigma_y alpha_r_dot = max(|v_heading|, 1 m/s) (alpha - alpha_r),
/// the lateral counterpart of the longitudinal relaxation (relaxedSlipRate, spec 2) with the same floor, so that
/// alpha_r settles on alpha at every speed and a tire must roll about sigma_y to build its side force.
/// @param relaxation_length_m sigma_y [m], > 0 (with sigma_y = 0 there is no state: use alpha itself);
///                            throws std::invalid_argument otherwise (a programming error, not an input)
[[nodiscard]] double relaxedSlipAngleRate(double alpha_relaxed, double alpha, double v_heading_mps,
                                          double relaxation_length_m);

/// The tire's force in the wheel's own axes [N].
struct CombinedSlipForce {
  double Fx_N = 0.0;  ///< along the wheel's heading (braking gives Fx < 0) [N]
  double Fy_N = 0.0;  ///< along the wheel's lateral axis (opposes the lateral sliding: alpha > 0 gives Fy < 0) [N]
};

/// Combined slip by the slip-vector method (spec 12): with s = sqrt(lambda^2 + tan^2 alpha),
///   Fx = -Fz mu_x(s) lambda / s,   Fy = -Fz mu_y(s) tan(alpha) / s,
/// each pure curve evaluated at the combined magnitude s, the directions taken from the slip components; both are 0
/// at s = 0 (and take their linear limits -Fz mu'(0) lambda, -Fz mu_y'(0) tan alpha as s -> 0, used below s = 1e-9).
/// mu_x is the runway's longitudinal curve (B, C, D), mu_y the lateral one with B_y, C_y and the same D.
/// Each curve is taken as max(0, mu(s)) (a departure from spec 12, docs/model.md section 15): with C > 2 (wet, ice)
/// mu_x(s) turns negative above s = tan(pi / C) / B, and a sliding tire's friction never turns into drive.
/// Pure longitudinal (alpha = 0) is the planar law -Fz mu(lambda) for |lambda| <= 1 (below every named runway's
/// zero of mu); pure lateral (lambda = 0) is -Fz mu_y(tan alpha).
/// The resultant never exceeds D Fz (both curves are bounded by D): the friction circle.
/// @param lambda     the longitudinal slip the force is taken at (kinematic or relaxed, spec 10) [-]
/// @param tan_alpha  tan of the slip angle the force is taken at (alpha or the relaxed alpha_r) [-]
/// @param Fz_N       the tire's normal load [N], >= 0
[[nodiscard]] CombinedSlipForce combinedSlipForce(double lambda, double tan_alpha, double Fz_N,
                                                  const PacejkaCoefficients& longitudinal,
                                                  const LateralPacejkaParams& lateral);

}  // namespace lgsim
