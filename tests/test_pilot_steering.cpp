// The pilot's nose-wheel steering law (spec 12) in a kinematic-bicycle closed loop, against the derivation of its
// default gains in gear_dynamics/pilot_steering.hpp, and its limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/pilot_steering.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct BicycleRun {
  double y_end_m = 0.0, psi_end_rad = 0.0;
  double y_min_m = 0.0;             // the deepest excursion past the centreline (an offset starts at y > 0)
  double max_abs_angle_rad = 0.0;
  double max_abs_rate_radps = 0.0;
};

/// The kinematic bicycle of the header's derivation, integrated exactly as written there (no small angles): main axle
/// at (x_m, y_m) with heading psi, y_m' = v sin(psi), psi' = v tan(delta) / L; the pilot measures the CG, a ahead of the
/// main axle, and the yaw rate, and sets delta every dt.
BicycleRun runBicycle(const PilotSteeringParams& p, double v, double y0_m, double psi0_rad, double duration_s) {
  const AircraftParams ac = referenceAircraft();
  const double a = ac.geometry.main_gear_aft_m, L = a + ac.geometry.nose_gear_ahead_m;
  const double dt = 1e-3;
  double y_m = y0_m - a * std::sin(psi0_rad), psi = psi0_rad, delta = 0.0;
  BicycleRun r;
  r.y_min_m = y0_m;
  for (double t = 0.0; t < duration_s; t += dt) {
    PilotSteeringMeasurement m;
    m.lateral_deviation_m = y_m + a * std::sin(psi);
    m.heading_rad = psi;
    m.yaw_rate_radps = v * std::tan(delta) / L;
    const double next = pilotSteeringAngle(p, delta, m, dt);
    r.max_abs_rate_radps = std::max(r.max_abs_rate_radps, std::abs(next - delta) / dt);
    delta = next;
    r.max_abs_angle_rad = std::max(r.max_abs_angle_rad, std::abs(delta));
    // Midpoint step of the bicycle with delta held.
    const double psi_mid = psi + 0.5 * dt * v * std::tan(delta) / L;
    y_m += dt * v * std::sin(psi_mid);
    psi += dt * v * std::tan(delta) / L;
    r.y_min_m = std::min(r.y_min_m, y_m + a * std::sin(psi));
  }
  r.y_end_m = y_m + a * std::sin(psi);
  r.psi_end_rad = psi;
  return r;
}

/// The header's linearised closed loop: omega_n^2 = k_y v^2 / (L + k_r v), zeta = k_psi / (2 sqrt(k_y (L + k_r v))).
struct Linear {
  double omega_radps, zeta;
};
Linear linearised(const PilotSteeringParams& p, double v) {
  const AircraftParams ac = referenceAircraft();
  const double L = ac.geometry.main_gear_aft_m + ac.geometry.nose_gear_ahead_m;
  return {std::sqrt(p.lateral_gain_rad_per_m * v * v / (L + p.yaw_rate_gain_s * v)),
          p.heading_gain / (2.0 * std::sqrt(p.lateral_gain_rad_per_m * (L + p.yaw_rate_gain_s * v)))};
}

TEST(PilotSteering, DefaultsAreWellDampedFromTenToSeventyMetresPerSecond) {
  const PilotSteeringParams p;
  EXPECT_NEAR(p.max_angle_rad, 10.0 * kDeg, 1e-15);   // spec 12
  EXPECT_NEAR(p.max_rate_radps, 20.0 * kDeg, 1e-15);  // spec 12
  for (double v : {10.0, 30.0, 50.0, 70.0}) {
    const Linear l = linearised(p, v);
    EXPECT_GE(l.zeta, 0.8) << v;
    EXPECT_LE(l.zeta, 1.0) << v;
  }
  EXPECT_NEAR(linearised(p, 70.0).omega_radps, 2.44, 0.01);
  EXPECT_NEAR(linearised(p, 10.0).omega_radps, 0.41, 0.01);
}

TEST(PilotSteering, KinematicBicycleReturnsToTheCentrelineWithoutOvershoot) {
  // From 2 m left of the centreline, heading straight: inside the limits the loop is the linear one, whose
  // excursion past the centreline is at most y0 exp(-pi zeta / sqrt(1 - zeta^2)) (< 1 % at zeta >= 0.83); allowed 2 %.
  const PilotSteeringParams p;
  for (double v : {10.0, 30.0, 50.0, 70.0}) {
    const Linear l = linearised(p, v);
    const double y0 = 2.0;
    const double t_end = 12.0 / (l.zeta * l.omega_radps);  // about 12 time constants of the envelope
    const BicycleRun r = runBicycle(p, v, y0, 0.0, t_end);
    EXPECT_LT(std::abs(r.y_end_m), 0.01 * y0) << v;
    EXPECT_LT(std::abs(r.psi_end_rad), 0.01 * kDeg) << v;
    const double bound = l.zeta < 1.0 ? std::exp(-std::numbers::pi * l.zeta / std::sqrt(1.0 - l.zeta * l.zeta)) : 0.0;
    EXPECT_GT(r.y_min_m, -(bound + 0.01) * y0) << v;
    EXPECT_LT(r.max_abs_angle_rad, p.max_angle_rad) << v;  // linear: the limits never reached
  }
}

TEST(PilotSteering, AHeadingErrorIsTakenOutAsWell) {
  const PilotSteeringParams p;
  for (double v : {10.0, 70.0}) {
    const Linear l = linearised(p, v);
    const BicycleRun r = runBicycle(p, v, 0.0, 2.0 * kDeg, 12.0 / (l.zeta * l.omega_radps));
    EXPECT_LT(std::abs(r.y_end_m), 0.02) << v;
    EXPECT_LT(std::abs(r.psi_end_rad), 0.01 * kDeg) << v;
  }
}

TEST(PilotSteering, TheAngleAndRateLimitsHoldFromALargeOffset) {
  // 40 m off (beyond the runway's edge) asks for k_y y = 0.32 rad > 10 deg at once: the rate limit, then the angle
  // limit act; at 20 m/s the bicycle then turns toward the centreline until the heading term takes the command back
  // inside the limit (psi about -22 deg) and the linear loop finishes.
  const PilotSteeringParams p;
  const BicycleRun r = runBicycle(p, 20.0, 40.0, 0.0, 40.0);
  EXPECT_LE(r.max_abs_angle_rad, p.max_angle_rad + 1e-15);
  EXPECT_NEAR(r.max_abs_angle_rad, p.max_angle_rad, 1e-12);  // it did saturate
  EXPECT_LE(r.max_abs_rate_radps, p.max_rate_radps * (1.0 + 1e-9));
  EXPECT_NEAR(r.max_abs_rate_radps, p.max_rate_radps, 1e-6 * p.max_rate_radps);
  EXPECT_LT(std::abs(r.y_end_m), 0.4);  // and still comes back
  EXPECT_GT(r.y_min_m, -0.1 * 40.0);
}

TEST(PilotSteering, OneStepIsTheRateLimitedThenAngleLimitedCommand) {
  PilotSteeringParams p;
  p.lateral_gain_rad_per_m = 0.01;
  p.heading_gain = 0.5;
  p.yaw_rate_gain_s = 0.1;
  PilotSteeringMeasurement m{3.0, -0.02, 0.05};
  const double cmd = -(0.01 * 3.0 + 0.5 * -0.02 + 0.1 * 0.05);
  EXPECT_DOUBLE_EQ(pilotSteeringCommand(p, m), cmd);
  // A long step reaches the command; a short one moves by max_rate dt toward it.
  EXPECT_DOUBLE_EQ(pilotSteeringAngle(p, 0.0, m, 1.0), cmd);
  EXPECT_DOUBLE_EQ(pilotSteeringAngle(p, 0.0, m, 1e-3), -p.max_rate_radps * 1e-3);
  EXPECT_DOUBLE_EQ(pilotSteeringAngle(p, 0.0, m, 0.0), 0.0);
  // Past the angle limit the command is clamped; a previous angle beyond it (a changed limit) is brought back.
  m.lateral_deviation_m = -100.0;
  EXPECT_DOUBLE_EQ(pilotSteeringAngle(p, 0.17, m, 1.0), p.max_angle_rad);
  EXPECT_DOUBLE_EQ(pilotSteeringAngle(p, 0.3, m, 1e-3), p.max_angle_rad);
  EXPECT_THROW((void)pilotSteeringAngle(p, 0.0, m, -1e-3), std::invalid_argument);
}

TEST(PilotSteering, ValidateNamesTheField) {
  auto field_of = [](PilotSteeringParams q) {
    try {
      q.validate();
    } catch (const FieldRangeError& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field_of(PilotSteeringParams{}), "none");
  PilotSteeringParams q;
  q.lateral_gain_rad_per_m = -1.0;
  EXPECT_EQ(field_of(q), "lateral_gain_rad_per_m");
  q = {};
  q.heading_gain = -0.1;
  EXPECT_EQ(field_of(q), "heading_gain");
  q = {};
  q.yaw_rate_gain_s = -0.1;
  EXPECT_EQ(field_of(q), "yaw_rate_gain_s");
  q = {};
  q.max_angle_rad = 0.0;
  EXPECT_EQ(field_of(q), "max_angle_rad");
  q = {};
  q.max_rate_radps = 0.0;
  EXPECT_EQ(field_of(q), "max_rate_radps");
}

}  // namespace
}  // namespace lgsim
