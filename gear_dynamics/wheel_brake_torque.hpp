// The brake torque that acts on a wheel, stiction included: the torque form of wheelSpinAcceleration
// (wheel_brake.hpp), for a multibody model where the brake is a torque between wheel and strut.
// Reference: spec section 4 ("holds a stopped wheel, never drives it backwards") and section 10.
#pragma once

namespace lgsim {

/// Brake torque on the wheel [N m], positive retarding forward rotation.
/// Spinning (omega > 0): the full capacity. At rest (omega <= 0): the torque that holds the wheel,
/// T_drive - Bw omega, while it is within the capacity (stiction); beyond it, the capacity (the wheel
/// breaks free forwards). The wheel's net torque T_drive - Bw omega - Tb then equals
/// J wheelSpinAcceleration(...) in every case.
/// @param drive_torque_Nm   torque of the tire force about the axle, spinning the wheel up [N m]
/// @param bearing_damping_Nms Bw [N m s]
/// @param brake_capacity_Nm Kb max(P - P0, 0) [N m], >= 0
[[nodiscard]] inline double brakeTorqueOnWheel(double omega_radps, double drive_torque_Nm, double bearing_damping_Nms,
                                               double brake_capacity_Nm) {
  if (omega_radps > 0.0) return brake_capacity_Nm;
  const double free_torque = drive_torque_Nm - bearing_damping_Nms * omega_radps;
  return free_torque <= brake_capacity_Nm ? free_torque : brake_capacity_Nm;
}

}  // namespace lgsim
