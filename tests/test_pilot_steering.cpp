// The pilot's nose-wheel steering law (spec 12): in a kinematic-bicycle closed loop against the header's linearised
// loop (gear_dynamics/pilot_steering.hpp), its limits, and its default gains on the linear single-track model with the
// tires' cornering stiffness, where they were chosen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include <Eigen/Dense>

#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/pilot_steering.hpp"
#include "gear_dynamics/tire_lateral.hpp"
#include "models/ground_loads.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The former default gains (k_y 0.008 rad/m, k_psi 0.38, k_r 0.03 s): the kinematic bicycle's closed-form tests run
/// with them (zeta 0.83-0.97; the yaw-rate term's algebraic loop k_r v / L <= 0.47 < 1, gear_dynamics/
/// pilot_steering.hpp), and the single-track model shows them unstable.
PilotSteeringParams formerGains() {
  PilotSteeringParams p;
  p.lateral_gain_rad_per_m = 0.008;
  p.heading_gain = 0.38;
  p.yaw_rate_gain_s = 0.03;
  return p;
}

struct BicycleRun {
  double y_end_m = 0.0, psi_end_rad = 0.0;
  double y_min_m = 0.0;             // the deepest excursion of the CG past the centreline (an offset starts at y > 0)
  double main_axle_y_min_m = 0.0;   // the same for the main axle, whose motion the header's linear loop describes
  double main_axle_first_zero_s = -1.0;  // when the main axle first crosses the centreline (-1: never)
  double max_abs_angle_rad = 0.0;
  double max_abs_rate_radps = 0.0;
  int rate_limited_samples = 0;     // samples where the rate limit, not the law, set the angle
  double psi_min_rad = 0.0;         // the heading's deepest value
  double psi_back_inside_rad = 0.0;  // the heading when the command first returns inside the angle limit after it
                                     // had left it (0: it never left)
  double t_back_inside_s = 0.0, y_back_inside_m = 0.0;  // when that happened, and the CG's deviation then
};

/// The kinematic bicycle of the header's derivation, integrated exactly as written there (no small angles): main axle
/// at (x_m, y_m) with heading psi, y_m' = v sin(psi), psi' = v tan(delta) / L; the pilot measures the CG, a ahead of the
/// main axle, and the yaw rate, and the library's pilotSteeringAngle sets delta every dt.
BicycleRun runBicycle(const PilotSteeringParams& p, double v, double y0_m, double psi0_rad, double duration_s) {
  const AircraftParams ac = referenceAircraft();
  const double a = ac.geometry.main_gear_aft_m, L = a + ac.geometry.nose_gear_ahead_m;
  const double dt = 1e-3;
  double y_m = y0_m - a * std::sin(psi0_rad), psi = psi0_rad, delta = 0.0;
  BicycleRun r;
  r.y_min_m = y0_m;
  r.main_axle_y_min_m = y_m;
  bool command_outside = false;
  for (double t = 0.0; t < duration_s; t += dt) {
    PilotSteeringMeasurement m;
    m.lateral_deviation_m = y_m + a * std::sin(psi);
    m.heading_rad = psi;
    m.yaw_rate_radps = v * std::tan(delta) / L;
    const double command = pilotSteeringCommand(p, m);
    if (std::abs(command) > p.max_angle_rad) command_outside = true;
    if (command_outside && r.psi_back_inside_rad == 0.0 && std::abs(command) <= p.max_angle_rad)
    {
      r.psi_back_inside_rad = psi;
      r.t_back_inside_s = t;
      r.y_back_inside_m = m.lateral_deviation_m;
    }
    const double next = pilotSteeringAngle(p, delta, m, dt);
    if (std::abs(next - delta) >= p.max_rate_radps * dt * (1.0 - 1e-12)) ++r.rate_limited_samples;
    r.max_abs_rate_radps = std::max(r.max_abs_rate_radps, std::abs(next - delta) / dt);
    delta = next;
    r.max_abs_angle_rad = std::max(r.max_abs_angle_rad, std::abs(delta));
    // Midpoint step of the bicycle with delta held.
    const double psi_mid = psi + 0.5 * dt * v * std::tan(delta) / L;
    const double y_m_before = y_m;
    y_m += dt * v * std::sin(psi_mid);
    psi += dt * v * std::tan(delta) / L;
    if (r.main_axle_first_zero_s < 0.0 && y_m_before > 0.0 && y_m <= 0.0)
      r.main_axle_first_zero_s = t + dt * y_m_before / (y_m_before - y_m);  // linear within the step
    r.y_min_m = std::min(r.y_min_m, y_m + a * std::sin(psi));
    r.main_axle_y_min_m = std::min(r.main_axle_y_min_m, y_m);
    r.psi_min_rad = std::min(r.psi_min_rad, psi);
  }
  r.y_end_m = y_m + a * std::sin(psi);
  r.psi_end_rad = psi;
  return r;
}

/// The header's linearised closed loop: omega_n^2 = k_y v^2 / (L + k_r v), zeta = k_psi / (2 sqrt(k_y (L + k_r v))).
/// `heading_gain` is the gain on psi in the main axle's loop: the header's k_psi, or k_psi + k_y a when the pilot
/// measures the CG (y = y_m + a psi).
struct Linear {
  double omega_radps, zeta;
};
Linear linearised(const PilotSteeringParams& p, double v, double heading_gain) {
  const AircraftParams ac = referenceAircraft();
  const double L = ac.geometry.main_gear_aft_m + ac.geometry.nose_gear_ahead_m;
  return {std::sqrt(p.lateral_gain_rad_per_m * v * v / (L + p.yaw_rate_gain_s * v)),
          heading_gain / (2.0 * std::sqrt(p.lateral_gain_rad_per_m * (L + p.yaw_rate_gain_s * v)))};
}
Linear linearised(const PilotSteeringParams& p, double v) { return linearised(p, v, p.heading_gain); }


TEST(PilotSteering, DefaultsAreSpec12sLimits) {
  const PilotSteeringParams p;
  EXPECT_NEAR(p.max_angle_rad, 10.0 * kDeg, 1e-15);   // spec 12
  EXPECT_NEAR(p.max_rate_radps, 20.0 * kDeg, 1e-15);  // spec 12
}

TEST(PilotSteering, TheClosedLoopOvershootsAndCrossesAsTheLinearisedLoopPredicts) {
  // The library's law on the bicycle from 2 m left of the centreline, heading straight, against the header's second-
  // order loop for the main axle (y_m(0) = y0, y_m'(0) = 0), with the CG measured (heading gain k_psi + k_y a):
  //   first zero at omega_d t = pi - acos(zeta),   deepest excursion -y0 exp(-pi zeta / sqrt(1 - zeta^2)),
  // omega_d = omega_n sqrt(1 - zeta^2). The rate limit sets the angle for the first 29-36 samples (k_y y0 = 0.92 deg
  // is more than 0.02 deg a sample) and the bicycle is not linear; both cost under 1 % here (measured 0.2-0.8 %), so
  // 3 % each way. From 30 m/s up zeta is clearly below 1 (at 10 m/s, zeta = 0.98: an overshoot of 1e-7 y0, no
  // longer a figure the comparison can resolve). The former default gains (the header: the defaults' yaw-rate term
  // cannot be run on the kinematic bicycle).
  const PilotSteeringParams p = formerGains();
  const AircraftParams ac = referenceAircraft();
  const double a = ac.geometry.main_gear_aft_m;
  const double y0 = 2.0;
  for (double v : {30.0, 50.0, 70.0}) {
    const Linear l = linearised(p, v, p.heading_gain + p.lateral_gain_rad_per_m * a);
    ASSERT_LT(l.zeta, 1.0);
    const double root = std::sqrt(1.0 - l.zeta * l.zeta);
    const double first_zero_s = (std::numbers::pi - std::acos(l.zeta)) / (l.omega_radps * root);
    const double overshoot_m = -y0 * std::exp(-std::numbers::pi * l.zeta / root);
    const BicycleRun r = runBicycle(p, v, y0, 0.0, 1.5 * std::numbers::pi / (l.omega_radps * root));
    EXPECT_GT(r.rate_limited_samples, 0) << v;  // the limiter did act at the start
    EXPECT_LT(r.max_abs_angle_rad, p.max_angle_rad) << v;  // the angle limit never reached
    EXPECT_NEAR(r.main_axle_first_zero_s, first_zero_s, 0.03 * first_zero_s) << v;
    EXPECT_NEAR(r.main_axle_y_min_m, overshoot_m, 0.03 * std::abs(overshoot_m)) << v;
  }
  // Without the CG's lever the damping is the header's figures: zeta = 0.97 at 10 m/s and 0.83 at 70 m/s.
  EXPECT_NEAR(linearised(p, 10.0).zeta, 0.97, 0.005);
  EXPECT_NEAR(linearised(p, 70.0).zeta, 0.83, 0.005);
}

TEST(PilotSteering, KinematicBicycleReturnsToTheCentrelineWithoutOvershoot) {
  // From 2 m left of the centreline, heading straight: after the first samples, where the rate limit sets the angle,
  // the loop is the linear one, whose excursion past the centreline is at most y0 exp(-pi zeta / sqrt(1 - zeta^2))
  // (< 1 % at zeta >= 0.83). The former default gains.
  const PilotSteeringParams p = formerGains();
  for (double v : {10.0, 30.0, 50.0, 70.0}) {
    const Linear l = linearised(p, v);
    const double y0 = 2.0;
    const double t_end = 12.0 / (l.zeta * l.omega_radps);  // about 12 time constants of the envelope
    const BicycleRun r = runBicycle(p, v, y0, 0.0, t_end);
    EXPECT_LT(std::abs(r.y_end_m), 0.01 * y0) << v;
    EXPECT_LT(std::abs(r.psi_end_rad), 0.01 * kDeg) << v;
    EXPECT_GT(r.y_min_m, -0.01 * y0) << v;
    EXPECT_LT(r.max_abs_angle_rad, p.max_angle_rad) << v;  // the angle limit is never reached
  }
}

TEST(PilotSteering, AHeadingErrorIsTakenOutAsWell) {
  const PilotSteeringParams p = formerGains();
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
  // inside the limit (at 0.62 s, psi = -16.7 deg, y = 38.6 m); the heading goes on to peak at -34.5 deg while the
  // loop, no longer limited, brings the aircraft back. The former default gains (the figures below are theirs).
  const PilotSteeringParams p = formerGains();
  const AircraftParams ac = referenceAircraft();
  const double v = 20.0, duration_s = 40.0;
  const BicycleRun r = runBicycle(p, v, 40.0, 0.0, duration_s);
  EXPECT_LE(r.max_abs_angle_rad, p.max_angle_rad + 1e-15);
  EXPECT_NEAR(r.max_abs_angle_rad, p.max_angle_rad, 1e-12);  // it did saturate
  EXPECT_LE(r.max_abs_rate_radps, p.max_rate_radps * (1.0 + 1e-9));
  EXPECT_NEAR(r.max_abs_rate_radps, p.max_rate_radps, 1e-6 * p.max_rate_radps);
  ASSERT_GT(r.t_back_inside_s, 0.0);
  EXPECT_NEAR(r.psi_back_inside_rad, -16.7 * kDeg, 0.1 * kDeg);
  EXPECT_NEAR(r.psi_min_rad, -34.5 * kDeg, 0.1 * kDeg);
  // From there the loop is the linear one (zeta = 0.95 with the CG's lever, omega_n = 0.79 rad/s): its envelope,
  // y_back / sqrt(1 - zeta^2) exp(-zeta omega_n (T - t_back)), is 2e-11 m at 40 s (measured 5e-12 m).
  const Linear l = linearised(p, v, p.heading_gain + p.lateral_gain_rad_per_m * ac.geometry.main_gear_aft_m);
  const double root = std::sqrt(1.0 - l.zeta * l.zeta);
  EXPECT_LT(std::abs(r.y_end_m),
            r.y_back_inside_m / root * std::exp(-l.zeta * l.omega_radps * (duration_s - r.t_back_inside_s)));
  // It crosses the centreline (the loop is underdamped) by about the linear loop's overshoot from a start at rest at
  // y_back, y_back exp(-pi zeta / sqrt(1 - zeta^2)) = 2.1 mm (measured 1.9 mm: the start is not at rest, and the
  // heading's 34 deg is not small); allowed half as much again.
  const double linear_overshoot_m = r.y_back_inside_m * std::exp(-std::numbers::pi * l.zeta / root);
  EXPECT_LT(r.y_min_m, 0.0);
  EXPECT_GT(r.y_min_m, -1.5 * linear_overshoot_m);
}

// ------------------------------------------------------------------------------ the linear single-track model
/// One operating point of the 3D model's ground roll: the speed, the runway under the nose wheel and under each main
/// wheel, braked at lambda = 0.1 (the oracle's) or rolling free.
struct OperatingPoint {
  double v_mps;
  const char *nose, *left, *right;
  bool braked;
};

/// A tire's cornering stiffness per newton of load at the braking slip lambda [1/rad]: -dFy/d(tan alpha) / Fz at
/// alpha -> 0 by the combined-slip law (spec 12), Fz mu_y(lambda) / lambda braked, Fz D C_y B_y free.
double corneringStiffnessPerN(const char* condition, double lambda, const LateralPacejkaParams& lateral) {
  PacejkaCoefficients tire;
  EXPECT_TRUE(findNamedCondition(condition, tire)) << condition;
  const double tan_alpha = 1e-6;
  return -combinedSlipForce(lambda, tan_alpha, 1.0, tire, lateral).Fy_N / tan_alpha;
}

/// The linear single-track model of the 3D model's lateral and yaw motion (the kinematic bicycle with finite
/// cornering stiffness, yaw inertia and the lateral relaxation lengths), the pilot's law closed around it (no limits).
/// State (v_y, r, psi, y, alpha_nose, alpha_main) in the 3D model's axes: m (v_y' + v r) = F_n + F_m,
/// Izz r' = b F_n - a F_m, psi' = r, y' = v psi + v_y, sigma alpha' = v (alpha_kinematic - alpha) with
/// alpha_nose = (v_y + b r) / v - delta, alpha_main = (v_y - a r) / v, F = -C alpha. Loads: Eqs. 2-3 (chute out) at
/// the mains' mean friction.
Eigen::Matrix<double, 6, 6> singleTrack(const PilotSteeringParams& p, const AircraftParams& ac,
                                        const OperatingPoint& op) {
  const double a = ac.geometry.main_gear_aft_m, b = ac.geometry.nose_gear_ahead_m, v = op.v_mps;
  const LateralPacejkaParams nose_tire{8.0, 1.3, 0.4}, main_tire{8.0, 1.3, 0.5};  // spec 12
  const double lambda = op.braked ? 0.1 : 0.0;
  double mu = 0.0;
  if (op.braked) {
    PacejkaCoefficients l, r;
    EXPECT_TRUE(findNamedCondition(op.left, l) && findNamedCondition(op.right, r));
    mu = 0.5 * (l.mu(lambda) + r.mu(lambda));
  }
  const GearLoads loads = quasiStaticGearLoads(ac, airframeForces(ac, v, true), mu);
  const double Cn = loads.nose_N * corneringStiffnessPerN(op.nose, 0.0, nose_tire);
  const double Cm = loads.main_per_wheel_N * (corneringStiffnessPerN(op.left, lambda, main_tire) +
                                              corneringStiffnessPerN(op.right, lambda, main_tire));
  const double m = ac.mass_kg, I = ac.yaw_inertia_kgm2;
  const double kn = v / nose_tire.relaxation_length_m, km = v / main_tire.relaxation_length_m;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A(0, 1) = -v;
  A(0, 4) = -Cn / m;
  A(0, 5) = -Cm / m;
  A(1, 4) = -b * Cn / I;
  A(1, 5) = a * Cm / I;
  A(2, 1) = 1.0;
  A(3, 0) = 1.0;
  A(3, 2) = v;
  // alpha_nose's kinematic value with delta = -(k_y y + k_psi psi + k_r r).
  A(4, 0) = kn / v;
  A(4, 1) = kn * (b / v + p.yaw_rate_gain_s);
  A(4, 2) = kn * p.heading_gain;
  A(4, 3) = kn * p.lateral_gain_rad_per_m;
  A(4, 4) = -kn;
  A(5, 0) = km / v;
  A(5, 1) = -km * a / v;
  A(5, 5) = -km;
  return A;
}

/// The smallest damping ratio of the closed loop's modes at every operating point (a real pole counts 1 when it
/// decays, -1 when it grows), and where it is.
struct WorstMode {
  double zeta = 2.0, growth_per_s = -1e9;
  OperatingPoint at{};
};
WorstMode worstMode(const PilotSteeringParams& p) {
  const AircraftParams ac = referenceAircraft();
  WorstMode w;
  const OperatingPoint kinds[] = {{0, "dry", "dry", "dry", false},  {0, "dry", "dry", "dry", true},
                                  {0, "wet", "wet", "wet", true},   {0, "ice", "ice", "ice", true},
                                  {0, "wet", "dry", "wet", true},   {0, "ice", "dry", "ice", true}};
  for (double v = 10.0; v <= 70.0; v += 5.0) {
    for (OperatingPoint op : kinds) {
      op.v_mps = v;
      const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> eig(singleTrack(p, ac, op));
      for (const std::complex<double>& e : eig.eigenvalues()) {
        w.growth_per_s = std::max(w.growth_per_s, e.real());
        const double zeta = std::abs(e.imag()) > 1e-9 ? -e.real() / std::abs(e) : (e.real() < 0.0 ? 1.0 : -1.0);
        if (zeta < w.zeta) {
          w.zeta = zeta;
          w.at = op;
        }
      }
    }
  }
  return w;
}

TEST(PilotSteering, TheDefaultsDampTheSingleTrackModelWhereTheFormerGainsLetItDiverge) {
  // The header's choice of the defaults: on the single-track model with the tires' cornering stiffness the steered
  // nose wheel makes the aircraft directionally unstable (spec 12) and the pilot's loop must stabilise it. The
  // defaults damp every mode at every operating point (measured: zeta >= 0.47); the former gains, tuned on the
  // kinematic bicycle, leave a mode that grows (braked on dry at speed).
  const WorstMode now = worstMode(PilotSteeringParams{});
  EXPECT_LT(now.growth_per_s, 0.0);
  EXPECT_GT(now.zeta, 0.4) << "at " << now.at.v_mps << " m/s, nose on " << now.at.nose;
  std::cout << "defaults: zeta >= " << now.zeta << " (" << now.at.v_mps << " m/s, nose " << now.at.nose << ", mains "
            << now.at.left << "/" << now.at.right << (now.at.braked ? ", braked" : ", free") << ")\n";
  const WorstMode former = worstMode(formerGains());
  EXPECT_GT(former.growth_per_s, 0.1);
  std::cout << "former gains: fastest growth " << former.growth_per_s << " 1/s\n";
  // Without steering (k = 0: the nose wheel held straight) the braked aircraft diverges too: the loop is needed.
  EXPECT_GT(worstMode(PilotSteeringParams{0.0, 0.0, 0.0}).growth_per_s, 0.1);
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
