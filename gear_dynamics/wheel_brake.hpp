// A wheel and how a brake torque acts on it, spinning or stopped: the one place the stiction rule and the
// "never turns backwards" rule are written; both models and the multibody brake element call these.
// Reference: spec section 4 ("holds a stopped wheel, never drives it backwards"), section 10 (stiction), the
// paper's Eq. 4 (wheel equation).
#pragma once

#include <algorithm>

namespace lgsim {

/// One wheel's spin parameters (for a lumped leg, `legs` wheels on one axle).
struct WheelParams {
  double rolling_radius_m = 0.35;   ///< r: rolling radius of the reduced model and the anti-skid's nominal radius [m], > 0
  double spin_inertia_kgm2 = 3.6;   ///< Jw: wheel, tire and rotors about the axle [kg m^2], > 0
  double bearing_damping_Nms = 1.0; ///< Bw: bearing viscous coefficient [N m s], >= 0

  /// Throws FieldRangeError naming the field.
  void validate() const;
  /// `legs` wheels on one lumped axle: inertia and damping scale, the radius does not.
  [[nodiscard]] WheelParams lumped(double legs) const {
    WheelParams w = *this;
    w.spin_inertia_kgm2 *= legs;
    w.bearing_damping_Nms *= legs;
    return w;
  }
};

/// Brake torque acting on the wheel [N m], positive retarding forward rotation (stiction, spec 10).
/// Spinning (omega > 0): the full capacity. At rest (omega <= 0): the torque that holds the wheel,
/// T_drive - Bw omega, while it is within the capacity; beyond it, the capacity (the wheel breaks free
/// forwards). So the brake never drives a wheel backwards.
/// @param drive_torque_Nm   mu Fz r: torque of the tire force about the axle, spinning the wheel up [N m]
/// @param bearing_damping_Nms Bw [N m s]
/// @param brake_capacity_Nm Kb max(P - P0, 0) [N m], >= 0
[[nodiscard]] inline double brakeTorqueOnWheel(double omega_radps, double drive_torque_Nm, double bearing_damping_Nms,
                                               double brake_capacity_Nm) {
  if (omega_radps > 0.0) return brake_capacity_Nm;
  const double free_torque = drive_torque_Nm - bearing_damping_Nms * omega_radps;
  return free_torque <= brake_capacity_Nm ? free_torque : brake_capacity_Nm;
}

/// Spin acceleration of a braked wheel [rad/s^2], the paper's Eq. 4 with stiction:
/// J omega_dot = T_drive - Bw omega - Tb, Tb = brakeTorqueOnWheel(...). A held wheel gets exactly 0.
[[nodiscard]] inline double wheelSpinAcceleration(double omega_radps, double drive_torque_Nm, double bearing_damping_Nms,
                                                  double brake_capacity_Nm, double inertia_kgm2) {
  const double free_torque = drive_torque_Nm - bearing_damping_Nms * omega_radps;
  return (free_torque - brakeTorqueOnWheel(omega_radps, drive_torque_Nm, bearing_damping_Nms, brake_capacity_Nm)) /
         inertia_kgm2;
}

/// A wheel whose spin rate crossed zero inside an integration step is put back at rest: the brake holds a
/// stopped wheel and never turns it backwards (its net torque is zero there). Returns the corrected rate.
[[nodiscard]] inline double withoutBackwardRotation(double omega_radps) { return std::max(omega_radps, 0.0); }

}  // namespace lgsim
