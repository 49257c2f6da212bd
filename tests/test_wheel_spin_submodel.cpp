// The wheel sub-model of the multibody model's multirate coupling (gear_dynamics/wheel_spin_submodel.hpp)
// against closed forms: locked-wheel slip relaxation, spin-down under brake and bearing, the valve's lag,
// the integrals it hands to the slow model, and the stop at zero spin.
#include <gtest/gtest.h>

#include <cmath>

#include "gear_dynamics/wheel_spin_submodel.hpp"

namespace lgsim {
namespace {

WheelSubmodelParams params() {
  WheelSubmodelParams p;
  p.spin_inertia_kgm2 = 7.2;
  p.bearing_damping_Nms = 2.0;
  // The plain relaxation equation (M3), without the refinements M3a-M3c, whose closed forms follow.
  p.tire_law = {0.25, 0.0, 1.0, 0.0};
  return p;
}

// A locked wheel (brake capacity far above the tire torque) at constant speed v and load Fz, with a linear
// friction law mu = c kappa: omega stays 0, kappa(t) = 1 - (1 - kappa0) exp(-v t / sigma), and
// int mu Fz dt = c Fz [T - (1 - kappa0) (sigma / v) (1 - exp(-v T / sigma))]; the strut carries the tire torque.
TEST(WheelSubmodel, LockedWheelRelaxesToFullSlip) {
  WheelSubmodelParams p = params();
  const double v = 40.0, Fz = 2e4, R = 0.45, c = 2.0, kappa0 = 0.1, T = 0.01;
  ASSERT_LT(c * Fz * R, brakeTorqueCapacity(p.brake, 10e6));  // the brake holds even at full slip
  WheelSubmodelInputs in{v, 0.0, Fz, 0.0, 0.0, 0.0, R, 10e6};
  WheelSubmodelState x{0.0, kappa0, 10e6};
  WheelSubmodelIntegrals acc;
  auto mu = [c](double slip, double) { return c * slip; };
  advanceWheelSubmodel(p, in, mu, x, acc, 0.0, T / 40, 40);
  const double decay = std::exp(-v * T / p.tire_law.relaxation_length_m);
  EXPECT_EQ(x.omega_radps, 0.0);
  EXPECT_NEAR(x.kappa, 1.0 - (1.0 - kappa0) * decay, 1e-7);
  const double int_mu_Fz = c * Fz * (T - (1.0 - kappa0) * p.tire_law.relaxation_length_m / v * (1.0 - decay));
  EXPECT_NEAR(acc.mu_load_Ns, int_mu_Fz, 1e-6 * int_mu_Fz);
  EXPECT_NEAR(acc.load_Ns, Fz * T, 1e-9 * Fz * T);
  EXPECT_NEAR(acc.strut_torque_Nms, int_mu_Fz * R, 1e-6 * int_mu_Fz * R);  // held: Tb = mu Fz R
  EXPECT_NEAR(acc.brake_work_J, 0.0, 1e-12);                               // a held wheel dissipates nothing
  EXPECT_NEAR(acc.slip_work_J, int_mu_Fz * v, 1e-6 * int_mu_Fz * v);       // all of mu Fz v slides
}

// Unloaded wheel spinning down under a constant brake capacity Tb and bearing Bw:
// omega(t) = (omega0 + Tb/Bw) exp(-Bw t / J) - Tb/Bw, and the dissipation equals the lost spin energy.
TEST(WheelSubmodel, SpinDownUnderBrakeAndBearing) {
  WheelSubmodelParams p = params();
  const double P = 1.3e6;  // held: command = pressure
  const double Tb = brakeTorqueCapacity(p.brake, P), Bw = p.bearing_damping_Nms, J = p.spin_inertia_kgm2;
  const double omega0 = 150.0, T = 0.02;
  WheelSubmodelInputs in{50.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.45, P};
  WheelSubmodelState x{omega0, 0.0, P};
  WheelSubmodelIntegrals acc;
  auto mu = [](double slip, double) { return slip; };
  advanceWheelSubmodel(p, in, mu, x, acc, 0.0, 0.0005, 40);
  const double omega_T = (omega0 + Tb / Bw) * std::exp(-Bw * T / J) - Tb / Bw;
  ASSERT_GT(omega_T, 0.0);
  EXPECT_NEAR(x.omega_radps, omega_T, 1e-9 * omega0);
  EXPECT_NEAR(acc.brake_work_J, 0.5 * J * (omega0 * omega0 - omega_T * omega_T), 1e-7 * 0.5 * J * omega0 * omega0);
  EXPECT_DOUBLE_EQ(x.pressure_Pa, P);
}

// The valve: a small step of command stays within the rate limit, so P(t) = Pc + (P0 - Pc) exp(-t / tau).
TEST(WheelSubmodel, ValveLag) {
  WheelSubmodelParams p = params();
  const double P0 = 5e6, Pc = 5.5e6, T = 0.01;
  WheelSubmodelInputs in{50.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.45, Pc};
  WheelSubmodelState x{100.0, 0.0, P0};
  WheelSubmodelIntegrals acc;
  auto mu = [](double slip, double) { return slip; };
  advanceWheelSubmodel(p, in, mu, x, acc, 0.0, 0.0005, 20);
  // RK4's truncation bound for this linear decay: steps (h/tau)^5 / 120 |Pc - P0|, about 3e-3 Pa here.
  const double h = 0.0005, bound = 20 * std::pow(h / p.brake.lag_s, 5) / 120 * (Pc - P0);
  EXPECT_NEAR(x.pressure_Pa, Pc + (P0 - Pc) * std::exp(-T / p.brake.lag_s), bound);
  // An unbraked wheel's pressure does not move.
  p.braked = false;
  WheelSubmodelState y{100.0, 0.0, 0.0};
  advanceWheelSubmodel(p, in, mu, y, acc, 0.0, 0.0005, 20);
  EXPECT_EQ(y.pressure_Pa, 0.0);
}

// Load and speed as straight lines from tau0: the integral of the load is exact.
TEST(WheelSubmodel, LinearLoadIntegral) {
  WheelSubmodelParams p = params();
  const double F0 = 5e4, Fdot = -2e6, tau0 = 0.003, T = 0.004;
  WheelSubmodelInputs in{50.0, -5.0, F0, Fdot, 0.02, 0.1, 0.45, 0.0};
  WheelSubmodelState x{50.0 / 0.45, 0.0, 0.0};
  WheelSubmodelIntegrals acc;
  auto mu = [](double, double) { return 0.0; };
  advanceWheelSubmodel(p, in, mu, x, acc, tau0, T / 4, 4);
  const double a = tau0, b = tau0 + T;
  EXPECT_NEAR(acc.load_Ns, F0 * T + 0.5 * Fdot * (b * b - a * a), 1e-9 * F0 * T);
}

// A wheel braked to a stop stays stopped (never turns backwards) and is held by the brake.
TEST(WheelSubmodel, StopsAtZeroAndIsHeld) {
  WheelSubmodelParams p = params();
  const double P = 10e6;
  WheelSubmodelInputs in{0.5, 0.0, 1e3, 0.0, 0.0, 0.0, 0.45, P};
  WheelSubmodelState x{0.5, 0.0, P};
  WheelSubmodelIntegrals acc;
  auto mu = [](double slip, double) { return 0.8 * std::tanh(10.0 * slip); };
  advanceWheelSubmodel(p, in, mu, x, acc, 0.0, 0.0005, 200);
  EXPECT_EQ(x.omega_radps, 0.0);
}

}  // namespace
}  // namespace lgsim
