// How a brake torque acts on a spinning or stopped wheel.
// Reference: spec section 4 ("holds a stopped wheel, never drives it backwards") and section 10 (stiction).
#pragma once

namespace lgsim {

/// Spin acceleration of a braked wheel [rad/s^2]:
/// J omega_dot = T_drive - Bw omega - Tb (the paper's Eq. 4), where T_drive = mu Fz r is the tire's torque.
/// The brake opposes rotation. A wheel at rest (omega <= 0) stays at rest while |T_drive - Bw omega| <= Tb
/// (stiction): then the result is 0, never negative, so the brake never drives it backwards.
/// @param drive_torque_Nm  mu Fz r: torque of the tire force about the axle, spinning the wheel up [N m]
/// @param bearing_damping_Nms Bw [N m s]
/// @param brake_capacity_Nm Kb max(P - P0, 0) [N m], >= 0
/// @param inertia_kgm2 J [kg m^2]
[[nodiscard]] inline double wheelSpinAcceleration(double omega_radps, double drive_torque_Nm, double bearing_damping_Nms,
                                                  double brake_capacity_Nm, double inertia_kgm2) {
  const double free_torque = drive_torque_Nm - bearing_damping_Nms * omega_radps;
  if (omega_radps <= 0.0) {
    // At rest: stiction holds it, or the excess over the brake turns it forwards.
    if (free_torque <= brake_capacity_Nm) return 0.0;
    return (free_torque - brake_capacity_Nm) / inertia_kgm2;
  }
  return (free_torque - brake_capacity_Nm) / inertia_kgm2;
}

}  // namespace lgsim
