// The fast part of a braked (or free) wheel as its own small model: wheel spin, relaxed slip, valve
// pressure and brake torque with stiction, driven by the hub's motion and the tire load, which the slow
// (airframe) model supplies as straight lines in time over one exchange interval. The multibody model's
// multirate coupling advances this at the controller rate inside each macro step of the articulated body
// (models/multibody/multibody_model.cpp); the laws are the same functions the monolithic model uses
// (wheel_brake.hpp, tire_slip.hpp, brake_actuator.hpp).
//
// Equations, over one step starting at tau = 0 (all inputs held or linear in tau):
//   v(tau)   = v0 + a tau                   hub speed along the runway [m/s]
//   Fz(tau)  = max(Fz0 + Fz_rate tau, 0)    tire load [N]
//   q(tau)   = q0 + q_dot tau               pitch rate of the strut (= fuselage) in ground [rad/s]
//   omega                                   spin of the wheel relative to its strut (the pin rate) [rad/s]
//   omega_g  = omega - q                    spin in ground (the tire's slip uses it)
//   kappa_dot, s_f = relaxedTireSlip(...)   (M3 with M3a-M3c, tire_slip.hpp; without relaxation s_f = kinematic slip)
//   T_drive  = mu(s_f) Fz R
//   Tb       = brakeTorqueOnWheel(omega, T_drive, Bw, Kb max(P - P0, 0))
//   J omega_g_dot = T_drive - Bw omega - Tb, so omega_dot = (T_drive - Bw omega - Tb) / J + q_dot,
//                   except that a held wheel (omega <= 0, free torque within the capacity) keeps omega_dot = 0
//   P_dot    = brakePressureRate(Pc, P)      (braked wheels; Pc held over the step)
// Integrated alongside (the exchange to the slow model and the energy bookkeeping):
//   int Fz, int mu Fz, int (Tb + Bw omega)  (the reaction on the strut), int (Tb + Bw omega) omega (brake and
//   bearing dissipation), int mu Fz (v - omega_g R) (slip dissipation at the contact).
// Integration: classical fourth-order Runge-Kutta with a fixed step; a wheel whose rate crosses zero inside
// a step is put back at rest (withoutBackwardRotation), as the monolithic model does at its samples.
#pragma once

#include <algorithm>
#include <cmath>

#include <limits>

#include "gear_dynamics/brake_actuator.hpp"
#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_brake.hpp"

namespace lgsim {

struct WheelSubmodelParams {
  double spin_inertia_kgm2 = 3.6;    ///< J (lumped axle) [kg m^2], > 0
  double bearing_damping_Nms = 1.0;  ///< Bw (lumped) [N m s], >= 0
  RelaxedSlipLaw tire_law;           ///< sigma and the relaxation tire's refinements (TireParams::relaxedSlipLaw)
  bool relaxation = true;            ///< relaxed slip state; false: the force slip is the kinematic slip
  bool braked = true;                ///< false: no brake (capacity 0, pressure stays)
  BrakeActuatorParams brake;         ///< valve and (lumped) torque gain
};

/// State of the sub-model.
struct WheelSubmodelState {
  double omega_radps = 0.0;  ///< spin relative to the strut [rad/s]
  double kappa = 0.0;        ///< relaxed slip [-]
  double pressure_Pa = 0.0;  ///< actuator pressure [Pa]
};

/// The slow model's motion over one step (tau from the step's start).
struct WheelSubmodelInputs {
  double hub_speed_mps = 0.0, hub_accel_mps2 = 0.0;
  double load_N = 0.0, load_rate_Nps = 0.0;
  double pitch_rate_radps = 0.0, pitch_accel_radps2 = 0.0;
  double radius_m = 0.0;  ///< loaded radius R, held [m], > 0
  double valve_command_Pa = 0.0;  ///< delayed command at the valve, held [Pa]
  double friction_slope = 0.0;  ///< mu'(0) of the runway under the tire, held [-] (0: the relaxation length constant)
};

/// Integrals over a step (accumulated by advanceWheelSubmodel).
struct WheelSubmodelIntegrals {
  double load_Ns = 0.0;            ///< int Fz dt
  double mu_load_Ns = 0.0;         ///< int mu Fz dt
  double strut_torque_Nms = 0.0;   ///< int (Tb + Bw omega) dt
  double brake_work_J = 0.0;       ///< int (Tb + Bw omega) omega dt
  double slip_work_J = 0.0;        ///< int mu Fz (v - omega_g R) dt
};

namespace detail {
struct WheelSubmodelRates {
  double omega, kappa, pressure;
  WheelSubmodelIntegrals integrand;
};

template <class Friction>
WheelSubmodelRates wheelSubmodelRates(const WheelSubmodelParams& p, const WheelSubmodelInputs& in, const Friction& mu_of,
                                      const WheelSubmodelState& x, double tau) {
  const double v = in.hub_speed_mps + in.hub_accel_mps2 * tau;
  const double Fz = std::max(in.load_N + in.load_rate_Nps * tau, 0.0);
  const double R = in.radius_m;
  const double omega_g = x.omega_radps - (in.pitch_rate_radps + in.pitch_accel_radps2 * tau);
  RelaxedSlip relaxed;
  if (p.relaxation)
    relaxed = relaxedTireSlip(p.tire_law, x.kappa, mu_of(x.kappa, tau), in.friction_slope, v, omega_g, R);
  const double force_slip = p.relaxation ? relaxed.force_slip : kinematicSlip(v, omega_g, R);
  const double mu = mu_of(force_slip, tau);
  const double drive = mu * Fz * R;
  const double capacity = p.braked ? brakeTorqueCapacity(p.brake, x.pressure_Pa) : 0.0;
  const double Tb = brakeTorqueOnWheel(x.omega_radps, drive, p.bearing_damping_Nms, capacity);
  const double free_torque = drive - p.bearing_damping_Nms * x.omega_radps;
  const bool held = x.omega_radps <= 0.0 && free_torque <= capacity;
  WheelSubmodelRates r{};
  r.omega = held ? 0.0 : (free_torque - Tb) / p.spin_inertia_kgm2 + in.pitch_accel_radps2;
  r.kappa = relaxed.kappa_rate;
  r.pressure = p.braked ? brakePressureRate(p.brake, in.valve_command_Pa, x.pressure_Pa) : 0.0;
  const double strut = Tb + p.bearing_damping_Nms * x.omega_radps;
  r.integrand = {Fz, mu * Fz, strut, strut * x.omega_radps, mu * Fz * (v - omega_g * R)};
  return r;
}
}  // namespace detail

/// Fixed RK4 steps needed over `interval_s` from tau0 so that the kinematic-slip part of the friction stays
/// inside RK4's stability region (|lambda dt| <= 1, the real-axis limit being 2.79, a margin for the state's
/// change over the interval). With the kinematic slip the spin disturbances of a wheel decay at
/// lambda = R^2 Fz S / (J max(|v|, 1 m/s)) (docs/model.md, M4), S the friction law's largest slope (B C D for the
/// magic formula): about 7 500 1/s for the nose wheel at 7 m/s. With the relaxation tire only the kinematic
/// slip's share of the force slip counts: (1 - w) below the blend speed (M3b) and w times the carcass damper's
/// share tau_c V / (sigma_eff + tau_c V) (M3c, carcassDamperShare). At least `minimum`.
[[nodiscard]] inline int stableWheelSubsteps(const WheelSubmodelParams& p, const WheelSubmodelInputs& in,
                                             const WheelSubmodelState& x, double mu_at_kappa, double tau0,
                                             double interval_s, int minimum) {
  const double v0 = std::abs(in.hub_speed_mps + in.hub_accel_mps2 * tau0);
  const double v1 = std::abs(in.hub_speed_mps + in.hub_accel_mps2 * (tau0 + interval_s));
  const double v = std::max(std::min(v0, v1), kSlipSpeedFloor_mps);
  const double Fz = std::max({in.load_N + in.load_rate_Nps * tau0, in.load_N + in.load_rate_Nps * (tau0 + interval_s), 0.0});
  double kinematic_share = 1.0;
  if (p.relaxation) {
    const RelaxedSlipLaw& law = p.tire_law;
    const double w = relaxedSlipWeight(v, law.blend_speed_mps);
    const double sigma_eff = law.relaxation_length_m *
                             slidingRelaxationShare(mu_at_kappa, x.kappa, in.friction_slope, law.sliding_share_min);
    kinematic_share = (1.0 - w) + w * carcassDamperShare(law.carcass_damping_time_s, sigma_eff, v);
  }
  const double rate = kinematic_share * in.radius_m * in.radius_m * Fz * in.friction_slope / (p.spin_inertia_kgm2 * v);
  const double needed = std::ceil(rate * interval_s);
  return std::max(minimum, needed < 1e6 ? int(needed) : 1000000);
}

/// Advances `x` by `steps` fixed RK4 steps of `dt` from tau = tau0 (tau measured from the inputs' origin) and
/// adds the integrals to `acc`. `mu_of(slip, tau)` is the friction law on the runway under the tire at tau.
template <class Friction>
void advanceWheelSubmodel(const WheelSubmodelParams& p, const WheelSubmodelInputs& in, const Friction& mu_of,
                          WheelSubmodelState& x, WheelSubmodelIntegrals& acc, double tau0, double dt, int steps) {
  using detail::wheelSubmodelRates;
  auto shifted = [](const WheelSubmodelState& s, const detail::WheelSubmodelRates& r, double h) {
    return WheelSubmodelState{s.omega_radps + h * r.omega, s.kappa + h * r.kappa, s.pressure_Pa + h * r.pressure};
  };
  double tau = tau0;
  for (int i = 0; i < steps; ++i) {
    const auto k1 = wheelSubmodelRates(p, in, mu_of, x, tau);
    const auto k2 = wheelSubmodelRates(p, in, mu_of, shifted(x, k1, dt / 2), tau + dt / 2);
    const auto k3 = wheelSubmodelRates(p, in, mu_of, shifted(x, k2, dt / 2), tau + dt / 2);
    const auto k4 = wheelSubmodelRates(p, in, mu_of, shifted(x, k3, dt), tau + dt);
    auto combine = [dt](double a, double b, double c, double d) { return dt / 6.0 * (a + 2.0 * b + 2.0 * c + d); };
    x.omega_radps = withoutBackwardRotation(x.omega_radps + combine(k1.omega, k2.omega, k3.omega, k4.omega));
    x.kappa += combine(k1.kappa, k2.kappa, k3.kappa, k4.kappa);
    x.pressure_Pa += combine(k1.pressure, k2.pressure, k3.pressure, k4.pressure);
    const auto &i1 = k1.integrand, &i2 = k2.integrand, &i3 = k3.integrand, &i4 = k4.integrand;
    acc.load_Ns += combine(i1.load_Ns, i2.load_Ns, i3.load_Ns, i4.load_Ns);
    acc.mu_load_Ns += combine(i1.mu_load_Ns, i2.mu_load_Ns, i3.mu_load_Ns, i4.mu_load_Ns);
    acc.strut_torque_Nms += combine(i1.strut_torque_Nms, i2.strut_torque_Nms, i3.strut_torque_Nms, i4.strut_torque_Nms);
    acc.brake_work_J += combine(i1.brake_work_J, i2.brake_work_J, i3.brake_work_J, i4.brake_work_J);
    acc.slip_work_J += combine(i1.slip_work_J, i2.slip_work_J, i3.slip_work_J, i4.slip_work_J);
    tau += dt;
  }
}

}  // namespace lgsim
