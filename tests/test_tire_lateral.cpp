// The lateral tire laws and combined slip against the closed forms of spec 12 ("Tire, each wheel").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/tire_lateral.hpp"
#include "gear_dynamics/tire_slip.hpp"

namespace lgsim {
namespace {

PacejkaCoefficients named(const char* name) {
  PacejkaCoefficients c;
  EXPECT_TRUE(findNamedCondition(name, c));
  return c;
}

// Spec 12 written out by hand, apart from the code under test.
double muY(double D, double x) { return D * std::sin(1.3 * std::atan(8.0 * x)); }

constexpr double kFz = 60e3;  // about a main wheel's load [N]

TEST(SlipAngle, IsAtan2OfTheContactVelocityAboveOneMetrePerSecond) {
  EXPECT_DOUBLE_EQ(slipAngle(3.0, 40.0), std::atan2(3.0, 40.0));
  EXPECT_DOUBLE_EQ(slipAngle(-3.0, -40.0), std::atan2(-3.0, 40.0));  // |v_heading|: rolling backward alike
  EXPECT_DOUBLE_EQ(slipAngle(1.0, 1.0), std::numbers::pi / 4.0);
  EXPECT_DOUBLE_EQ(slipAngle(0.0, 25.0), 0.0);
}

TEST(SlipAngle, IsRegularisedBelowOneMetrePerSecondLikeTheLongitudinalSlip) {
  // The heading speed is held at kSlipSpeedFloor_mps: a wheel at rest has atan(v_lateral / 1 m/s), not +-90 deg.
  EXPECT_DOUBLE_EQ(kSlipSpeedFloor_mps, 1.0);
  EXPECT_DOUBLE_EQ(slipAngle(0.2, 0.0), std::atan(0.2));
  EXPECT_DOUBLE_EQ(slipAngle(0.2, 0.3), std::atan(0.2));
  EXPECT_DOUBLE_EQ(slipAngle(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(slipAngle(-0.5, 1e-12), -std::atan(0.5));
}

TEST(LateralRelaxation, RateIsTheClosedFormAndSettlesOnTheSlipAngle) {
  // sigma_y alpha_r_dot = max(|v|, 1) (alpha - alpha_r).
  EXPECT_DOUBLE_EQ(relaxedSlipAngleRate(0.01, 0.05, 30.0, 0.5), 30.0 * 0.04 / 0.5);
  EXPECT_DOUBLE_EQ(relaxedSlipAngleRate(0.01, 0.05, -30.0, 0.4), 30.0 * 0.04 / 0.4);
  EXPECT_DOUBLE_EQ(relaxedSlipAngleRate(0.05, 0.01, 0.2, 0.5), 1.0 * -0.04 / 0.5);  // the floor
  EXPECT_DOUBLE_EQ(relaxedSlipAngleRate(0.03, 0.03, 50.0, 0.5), 0.0);
  // Rolling a distance d at constant speed, alpha_r - alpha decays as exp(-d / sigma_y): integrate 1 m at 20 m/s.
  const double v = 20.0, sigma = 0.5, alpha = 0.08, dt = 1e-5;
  double ar = 0.0;
  for (int k = 0; k < 5000; ++k) {  // 0.05 s, 1 m
    const double k1 = relaxedSlipAngleRate(ar, alpha, v, sigma);
    const double k2 = relaxedSlipAngleRate(ar + 0.5 * dt * k1, alpha, v, sigma);
    ar += dt * k2;
  }
  EXPECT_NEAR(ar, alpha * (1.0 - std::exp(-1.0 / sigma)), 1e-9);
}

TEST(LateralRelaxation, ZeroLengthHasNoStateAndIsRefused) {
  EXPECT_THROW((void)relaxedSlipAngleRate(0.0, 0.1, 10.0, 0.0), std::invalid_argument);
}

TEST(CombinedSlip, PureLateralIsTheLateralMagicFormulaAtTanAlpha) {
  // lambda = 0: s = |tan alpha|, so Fy = -Fz mu_y(|tan alpha|) sign(alpha) = -Fz mu_y(tan alpha), Fx = 0.
  const LateralPacejkaParams lat;
  for (const char* r : {"dry", "wet", "ice"}) {
    const PacejkaCoefficients c = named(r);
    for (double alpha_deg : {-20.0, -6.0, -1.0, 0.5, 2.0, 5.0, 10.0, 30.0}) {
      const double t = std::tan(alpha_deg * std::numbers::pi / 180.0);
      const CombinedSlipForce f = combinedSlipForce(0.0, t, kFz, c, lat);
      EXPECT_DOUBLE_EQ(f.Fx_N, 0.0);
      EXPECT_NEAR(f.Fy_N, -kFz * muY(c.D, t), 1e-9 * kFz) << r << " " << alpha_deg;
    }
  }
}

TEST(CombinedSlip, PureLongitudinalIsThePlanarLaw) {
  const LateralPacejkaParams lat;
  for (const char* r : {"dry", "wet", "ice"}) {
    const PacejkaCoefficients c = named(r);
    for (double lambda : {-0.3, -0.02, 0.01, 0.05, 0.117, 0.2, 0.5, 1.0}) {
      const CombinedSlipForce f = combinedSlipForce(lambda, 0.0, kFz, c, lat);
      EXPECT_NEAR(f.Fx_N, -c.mu(lambda) * kFz, 1e-9 * kFz) << r << " " << lambda;
      EXPECT_DOUBLE_EQ(f.Fy_N, 0.0);
    }
  }
}

TEST(CombinedSlip, AtAFixedSlipAngleTheLateralForceFallsAsTheBrakingSlipRises) {
  // Spec 12, issue 14's test: |Fy| = Fz mu_y(s) tan(alpha) / s with s = sqrt(lambda^2 + tan^2 alpha) grows in lambda
  // only through s, and mu_y(s) / s (the curve's secant slope) falls with s for C_y <= 2.
  const LateralPacejkaParams lat;
  for (const char* r : {"dry", "wet", "ice"}) {
    const PacejkaCoefficients c = named(r);
    for (double alpha_deg : {1.0, 4.0, 8.0}) {
      const double t = std::tan(alpha_deg * std::numbers::pi / 180.0);
      double previous = std::abs(combinedSlipForce(0.0, t, kFz, c, lat).Fy_N);
      for (double lambda = 0.01; lambda <= 1.0 + 1e-12; lambda += 0.01) {
        const CombinedSlipForce f = combinedSlipForce(lambda, t, kFz, c, lat);
        const double s = std::sqrt(lambda * lambda + t * t);
        EXPECT_NEAR(f.Fy_N, -kFz * muY(c.D, s) * t / s, 1e-9 * kFz);
        EXPECT_NEAR(f.Fx_N, -kFz * c.mu(s) * lambda / s, 1e-9 * kFz);
        EXPECT_LT(std::abs(f.Fy_N), previous) << r << " alpha " << alpha_deg << " deg, lambda " << lambda;
        previous = std::abs(f.Fy_N);
      }
    }
  }
  // The ratios to the free-rolling side force on dry at alpha = 4 deg are those of the secant slopes mu_y(s) / s.
  const PacejkaCoefficients dry = named("dry");
  const double t = std::tan(4.0 * std::numbers::pi / 180.0);
  const double free_rolling = combinedSlipForce(0.0, t, kFz, dry, lat).Fy_N;
  const double at_peak_slip = combinedSlipForce(0.1, t, kFz, dry, lat).Fy_N;
  const double locked = combinedSlipForce(1.0, t, kFz, dry, lat).Fy_N;
  const double s_peak = std::hypot(0.1, t), s_locked = std::hypot(1.0, t);
  EXPECT_NEAR(at_peak_slip / free_rolling, (muY(0.8, s_peak) / s_peak) / (muY(0.8, t) / t), 1e-12);
  EXPECT_NEAR(locked / free_rolling, (muY(0.8, s_locked) / s_locked) / (muY(0.8, t) / t), 1e-12);
  EXPECT_LT(locked / free_rolling, at_peak_slip / free_rolling);
}

TEST(CombinedSlip, ZeroSlipGivesZeroForceAndSmallSlipTheLinearLimit) {
  const LateralPacejkaParams lat;
  const PacejkaCoefficients dry = named("dry");
  const CombinedSlipForce zero = combinedSlipForce(0.0, 0.0, kFz, dry, lat);
  EXPECT_EQ(zero.Fx_N, 0.0);
  EXPECT_EQ(zero.Fy_N, 0.0);
  // Either side of the 1e-9 switch to the limit the force is continuous: mu(s)/s -> D C B.
  for (double s : {1e-12, 0.999e-9, 1.001e-9, 1e-7}) {
    const CombinedSlipForce f = combinedSlipForce(0.6 * s, 0.8 * s, kFz, dry, lat);
    EXPECT_NEAR(f.Fx_N, -kFz * dry.D * dry.C * dry.B * 0.6 * s, 1e-6 * kFz * dry.D * dry.C * dry.B * s);
    EXPECT_NEAR(f.Fy_N, -kFz * dry.D * 1.3 * 8.0 * 0.8 * s, 1e-6 * kFz * dry.D * 1.3 * 8.0 * s);
  }
}

TEST(CombinedSlip, IsOddInEachSlipComponent) {
  const LateralPacejkaParams lat;
  const PacejkaCoefficients wet = named("wet");
  for (double lambda : {0.02, 0.15, 0.7}) {
    for (double t : {0.01, 0.07, 0.3}) {
      const CombinedSlipForce f = combinedSlipForce(lambda, t, kFz, wet, lat);
      const CombinedSlipForce fl = combinedSlipForce(-lambda, t, kFz, wet, lat);
      const CombinedSlipForce ft = combinedSlipForce(lambda, -t, kFz, wet, lat);
      EXPECT_LT(f.Fx_N, 0.0);  // braking slip: force against the heading
      EXPECT_LT(f.Fy_N, 0.0);  // positive lateral sliding: force against it
      EXPECT_DOUBLE_EQ(fl.Fx_N, -f.Fx_N);
      EXPECT_DOUBLE_EQ(fl.Fy_N, f.Fy_N);
      EXPECT_DOUBLE_EQ(ft.Fx_N, f.Fx_N);
      EXPECT_DOUBLE_EQ(ft.Fy_N, -f.Fy_N);
    }
  }
}

TEST(CombinedSlip, ASlidingTireNeverPushesTheWayItSlides) {
  // With C > 2 (wet 2.0192, ice 2.0875) the pure longitudinal curve D sin(C atan(B s)) turns negative above
  // s = tan(pi / C) / B (ice 2.11, wet 8.15), which the slip-vector magnitude reaches at large slip angles. Each curve
  // is taken as max(0, mu(s)): the force opposes each slip component for every slip, up to tan alpha = 20.
  const LateralPacejkaParams lat;
  for (const char* r : {"dry", "wet", "ice"}) {
    const PacejkaCoefficients c = named(r);
    for (double lambda = -1.0; lambda <= 1.0 + 1e-12; lambda += 0.05) {
      for (double t = -20.0; t <= 20.0 + 1e-12; t += 0.1) {
        const CombinedSlipForce f = combinedSlipForce(lambda, t, 50e3, c, lat);
        EXPECT_LE(f.Fx_N * lambda, 0.0) << r << " lambda " << lambda << " tan alpha " << t;
        EXPECT_LE(f.Fy_N * t, 0.0) << r << " lambda " << lambda << " tan alpha " << t;
      }
    }
  }
  // The reviewer's case: ice, Fz 50 kN, a locked wheel (lambda 1) at tan alpha 3 has s = sqrt(10) = 3.16 > 2.11, where
  // mu_x(s) < 0; clamped, the tire makes no longitudinal force there (it gave +145 N, a braked wheel driving).
  const PacejkaCoefficients ice = named("ice");
  ASSERT_LT(ice.mu(std::sqrt(10.0)), 0.0);
  EXPECT_EQ(combinedSlipForce(1.0, 3.0, 50e3, ice, lat).Fx_N, 0.0);
}

TEST(CombinedSlip, TheResultantStaysInsideTheFrictionCircle) {
  // |F| = Fz sqrt(mu_x(s)^2 lambda^2 + mu_y(s)^2 tan^2 alpha) / s <= D Fz, since both curves are bounded by D;
  // it holds for every C_y in (0, 2], not only C_y <= C.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> slip(-1.2, 1.2), tan_a(-1.5, 1.5), cy(0.05, 2.0), by(0.5, 30.0);
  for (const char* r : {"dry", "wet", "ice"}) {
    const PacejkaCoefficients c = named(r);
    for (int k = 0; k < 2000; ++k) {
      LateralPacejkaParams lat;
      lat.C_y = cy(rng);
      lat.B_y_per_rad = by(rng);
      const CombinedSlipForce f = combinedSlipForce(slip(rng), tan_a(rng), kFz, c, lat);
      EXPECT_LE(std::hypot(f.Fx_N, f.Fy_N), c.D * kFz * (1.0 + 1e-12));
    }
    // On the slip direction where both curves peak together the circle is reached: s at the longitudinal peak with
    // the lateral shape chosen to peak there too.
    LateralPacejkaParams same;
    same.C_y = c.C <= 2.0 ? c.C : 2.0;
    same.B_y_per_rad = std::tan(std::numbers::pi / (2.0 * same.C_y)) / c.peakSlip();
    const double s = c.peakSlip();
    const CombinedSlipForce f = combinedSlipForce(s * 0.6, s * 0.8, kFz, c, same);
    EXPECT_NEAR(std::hypot(f.Fx_N, f.Fy_N), c.D * kFz, 1e-9 * kFz);
  }
}

TEST(LateralPacejkaParams, DefaultsAreSpec12sAndValidateNamesTheField) {
  const LateralPacejkaParams p;
  EXPECT_DOUBLE_EQ(p.B_y_per_rad, 8.0);
  EXPECT_DOUBLE_EQ(p.C_y, 1.3);
  EXPECT_DOUBLE_EQ(p.relaxation_length_m, 0.5);
  EXPECT_NO_THROW(p.validate());
  auto stem_of = [](LateralPacejkaParams q) {
    try {
      q.validate();
    } catch (const FieldRangeError& e) {
      return e.field();
    }
    return std::string("none");
  };
  LateralPacejkaParams q = p;
  q.B_y_per_rad = 0.0;
  EXPECT_EQ(stem_of(q), "B_y_per_rad");
  q = p;
  q.C_y = 2.1;
  EXPECT_EQ(stem_of(q), "C_y");
  q = p;
  q.C_y = 2.0;
  EXPECT_EQ(stem_of(q), "none");
  q = p;
  q.relaxation_length_m = -0.1;
  EXPECT_EQ(stem_of(q), "relaxation_length_m");
  q = p;
  q.relaxation_length_m = 0.0;
  EXPECT_EQ(stem_of(q), "none");
}

}  // namespace
}  // namespace lgsim
