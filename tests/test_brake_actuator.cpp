// Brake actuator (spec 4) and the wheel's stiction (spec 10), against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "gear_dynamics/brake_actuator.hpp"
#include "gear_dynamics/wheel_brake.hpp"

namespace lgsim {
namespace {

TEST(BrakeActuator, TorqueLawAndMaximum) {
  BrakeActuatorParams p;
  EXPECT_DOUBLE_EQ(brakeTorqueCapacity(p, 0.2e6), 0.0);  // below the return spring: no torque
  EXPECT_NEAR(brakeTorqueCapacity(p, 5.3e6), 2000.0 * 5.0, 1e-9);
  EXPECT_NEAR(p.maxTorque(), 19.4e3, 1e-9);  // spec 4: Tb_max = 19.4 kN m
}

TEST(BrakeActuator, LagAndRateLimit) {
  BrakeActuatorParams p;
  // Far from the target the rate limit binds: 400 MPa/s.
  EXPECT_DOUBLE_EQ(brakePressureRate(p, 10e6, 0.0), 400e6);
  EXPECT_DOUBLE_EQ(brakePressureRate(p, 0.0, 10e6), -400e6);
  // Close to it, the first-order lag: (Pc - P) / tau.
  EXPECT_NEAR(brakePressureRate(p, 5.1e6, 5.0e6), 0.1e6 / 0.015, 1e-6);
  // Commands beyond the supply are clamped to it.
  EXPECT_NEAR(brakePressureRate(p, 50e6, 9.99e6), 0.01e6 / 0.015, 1e-6);
}

TEST(BrakeActuator, StepResponseOfTheIntegratedLaw) {
  // Integrate P_dot for a 10 MPa step: rate-limited ramp until (Pc - P)/tau = 400 MPa/s, i.e. P = 4 MPa
  // at t = 10 ms, then exponential with tau: P(t) = 10 - 6 exp(-(t - 0.01)/0.015) MPa.
  BrakeActuatorParams p;
  double P = 0.0;
  const double dt = 1e-6;
  for (double t = 0.0; t < 0.04 - 1e-12; t += dt) {
    const double k1 = brakePressureRate(p, 10e6, P);
    const double k2 = brakePressureRate(p, 10e6, P + 0.5 * dt * k1);
    P += dt * k2;
  }
  EXPECT_NEAR(P, 10e6 - 6e6 * std::exp(-(0.04 - 0.01) / 0.015), 2e3);
}

TEST(CommandDelayLine, DelaysAndHolds) {
  CommandDelayLine d(0.005, 0.0);
  d.issue(0.000, 10.0);
  d.issue(0.001, 20.0);
  EXPECT_DOUBLE_EQ(d.delayedAt(0.0049), 0.0);
  EXPECT_DOUBLE_EQ(d.nextChangeAfter(0.0049), 0.005);
  EXPECT_DOUBLE_EQ(d.delayedAt(0.0050), 10.0);
  EXPECT_DOUBLE_EQ(d.delayedAt(0.0055), 10.0);
  EXPECT_DOUBLE_EQ(d.delayedAt(0.0061), 20.0);
  EXPECT_TRUE(std::isinf(d.nextChangeAfter(0.0061)));
}

TEST(WheelBrake, StictionHoldsAStoppedWheelAndNeverDrivesItBackwards) {
  // At rest with brake capacity above the tire torque: stays at rest.
  EXPECT_DOUBLE_EQ(wheelSpinAcceleration(0.0, 1000.0, 1.0, 5000.0, 3.6), 0.0);
  // At rest with no tire torque at all: the brake does not turn it backwards.
  EXPECT_DOUBLE_EQ(wheelSpinAcceleration(0.0, 0.0, 1.0, 5000.0, 3.6), 0.0);
  // At rest with the tire torque above the brake: it spins up with the excess.
  EXPECT_NEAR(wheelSpinAcceleration(0.0, 6000.0, 1.0, 5000.0, 3.6), 1000.0 / 3.6, 1e-12);
  // Spinning: Eq. 4, J omega_dot = mu Fz r - Bw omega - Tb.
  EXPECT_NEAR(wheelSpinAcceleration(100.0, 6000.0, 1.0, 5000.0, 3.6), (6000.0 - 100.0 - 5000.0) / 3.6, 1e-12);
}

}  // namespace
}  // namespace lgsim
