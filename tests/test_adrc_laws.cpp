// Han's ADRC laws (spec 6; the paper's Eqs. 17-18) against hand-computed values and closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "controller/adrc.hpp"
#include "controller/adrc_laws.hpp"

namespace lgsim::adrc {
namespace {

TEST(AdrcSign, IsZeroAtZero) {
  EXPECT_EQ(sign(0.0), 0.0);
  EXPECT_EQ(sign(-0.0), 0.0);
  EXPECT_EQ(sign(1e-300), 1.0);
  EXPECT_EQ(sign(-2.0), -1.0);
}

TEST(AdrcFal, MatchesHandComputedValues) {
  EXPECT_NEAR(fal(0.5, 0.5, 0.01), std::sqrt(0.5), 1e-12);      // |e| > delta: |e|^alpha sign(e)
  EXPECT_NEAR(fal(-0.04, 0.25, 0.01), -0.4472135955, 1e-9);     // -(0.04)^0.25
  EXPECT_NEAR(fal(0.005, 0.5, 0.01), 0.05, 1e-12);              // linear zone: e / delta^(1 - alpha)
  EXPECT_NEAR(fal(0.005, 0.75, 0.01), 0.005 / std::pow(0.01, 0.25), 1e-12);
  EXPECT_NEAR(fal(2.0, 1.5, 0.01), std::pow(2.0, 1.5), 1e-12);
  EXPECT_EQ(fal(0.0, 0.5, 0.01), 0.0);
}

TEST(AdrcFal, IsContinuousAtTheEdgeOfItsLinearZone) {
  for (double alpha : {0.25, 0.5, 0.75, 1.0, 1.5}) {
    for (double delta : {0.001, 0.01, 0.2}) {
      for (double s : {1.0, -1.0}) {
        const double inside = fal(s * delta * (1.0 - 1e-9), alpha, delta);
        const double outside = fal(s * delta * (1.0 + 1e-9), alpha, delta);
        EXPECT_NEAR(inside, outside, 1e-8 * std::abs(outside) + 1e-15) << alpha << " " << delta;
        EXPECT_NEAR(fal(s * delta, alpha, delta), s * std::pow(delta, alpha), 1e-12);
      }
    }
  }
}

TEST(AdrcFhan, MatchesHandComputedValues) {
  // Far from the origin: the bang-bang branch, -r sign(a). d = 0.01, a = 0.1365..., sa = 0.
  EXPECT_DOUBLE_EQ(fhan(1.0, 0.0, 100.0, 0.01), -100.0);
  EXPECT_DOUBLE_EQ(fhan(-1.0, 0.0, 100.0, 0.01), 100.0);
  // Inside the linear zone (|y| < d, |a| < d): fhan = -r a / d with a = x1 + h x2 = 0.001: -10.
  EXPECT_NEAR(fhan(0.001, 0.0, 100.0, 0.01), -10.0, 1e-9);
  // y = d exactly: sign(y - d) = sign(0) = 0, so sy = 1/2; a1 = 0.03, a2 = 0.02, a = 0.02, sa = 0: -r.
  EXPECT_NEAR(fhan(0.0, 1.0, 100.0, 0.01), -100.0, 1e-9);
  // At the origin it does nothing.
  EXPECT_EQ(fhan(0.0, 0.0, 100.0, 0.01), 0.0);
}

TEST(TrackingDifferentiator, FollowsAUnitStepWithoutOvershootNearTheTimeOptimalTime) {
  // Time-optimal for x'' = u, |u| <= r0, from rest at 0 to rest at 1: t* = 2 sqrt(1 / r0).
  const double r0 = 100.0, h = 0.001;
  const double t_optimal = 2.0 / std::sqrt(r0);
  TrackingDifferentiator td;
  double t_reached = -1.0;
  double v1_max = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    td.step(1.0, r0, h, h);
    v1_max = std::max(v1_max, td.v1);
    if (t_reached < 0.0 && std::abs(td.v1 - 1.0) < 1e-3 && std::abs(td.v2) < 0.05) t_reached = k * h;
  }
  EXPECT_LE(v1_max, 1.0 + 1e-9);  // no overshoot
  EXPECT_GT(t_reached, 0.95 * t_optimal);
  EXPECT_LT(t_reached, 1.10 * t_optimal);
  EXPECT_NEAR(td.v1, 1.0, 1e-9);
}

TEST(TrackingDifferentiator, AsAMeasurementFilterCutsWhiteNoiseByItsLinearZonesNoiseGain) {
  // The measurement pre-filter (AdrcParams::measurement_td_h0_s): the TD toward a noisy measurement y_k. In fhan's
  // linear zone (r h0^2 far above the signal) it is the linear filter x_k+1 = T x_k + b y_k with
  // T = [[1, h], [-h/h0^2, 1 - 2h/h0]], b = (0, h/h0^2), output v1 = x(0); white noise of variance s^2 leaves it
  // with variance s^2 sum_k (c T^k b)^2, c = (1, 0), summed here to convergence. The simulated standard deviation
  // over 40000 samples must agree within its sampling error (about 1 %; 4 % allowed for the filter's correlation).
  const double h = 0.001, r = 1e6, sigma = 1e-3;
  for (double h0 : {2e-3, 5e-3}) {
    double gain2 = 0.0;
    double x0 = 0.0, x1 = h / (h0 * h0);  // T^0 b
    for (int k = 0; k < 100000; ++k) {
      gain2 += x0 * x0;
      const double n0 = x0 + h * x1, n1 = -h / (h0 * h0) * x0 + (1.0 - 2.0 * h / h0) * x1;
      x0 = n0;
      x1 = n1;
    }
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, sigma);
    TrackingDifferentiator td;
    double sum = 0.0, sum2 = 0.0;
    const int skip = 1000, n = 40000;
    for (int k = 0; k < skip + n; ++k) {
      td.step(noise(rng), r, h0, h);
      if (k < skip) continue;
      sum += td.v1;
      sum2 += td.v1 * td.v1;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(sd, sigma * std::sqrt(gain2), 0.04 * sigma * std::sqrt(gain2)) << "h0 " << h0;
    EXPECT_LT(sd, 0.5 * sigma);  // it does filter: at h0 = 2h the noise is more than halved
  }
}

TEST(TrackingDifferentiator, AsAMeasurementFilterWithH0EqualToHIsThePreviousSamplesMeasurement) {
  // In fhan's linear zone with h0 = h: v1(k+1) = v1 + h v2 and v2(k+1) = -v1/h - v2 + y(k)/h give
  // two steps after state (v1, v2) the new v1 is exactly the y of the first of them (deadbeat): at sample k the
  // ESO sees y(k - 1), whatever the signal; a slip-like signal with noise shows it.
  const double h = 0.001;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 2e-3);
  TrackingDifferentiator td;
  td.v1 = 0.1;
  std::vector<double> y;
  for (int k = 0; k < 400; ++k) {
    y.push_back(0.1 + 0.02 * std::sin(40.0 * k * h) + noise(rng));
    td.step(y.back(), 1e6, h, h);
    if (k >= 2) EXPECT_NEAR(td.v1, y[k - 1], 1e-12) << k;  // v1 after step k is y(k - 1)
  }
}

// The filter time the ADRC gives the measurement TD: 0 when off; never below h, the TD's deadbeat case (the test
// above): below h its linear zone's double pole 1 - h/h0 is negative (ringing), below h/2 outside the unit circle;
// with v_f set, h0 v_f / v above that floor.
TEST(TrackingDifferentiator, AsAMeasurementFilterItsTimeNeverFallsBelowTheSampleTime) {
  const double h = 0.001;
  AdrcParams p;
  EXPECT_EQ(p.measurementFilterTime(30.0, h), 0.0);  // off by default
  p.measurement_td_h0_s = 0.3 * h;
  EXPECT_EQ(p.measurementFilterTime(30.0, h), h);    // constant, asked below h
  p.measurement_td_h0_s = 3.0 * h;
  EXPECT_EQ(p.measurementFilterTime(30.0, h), 3.0 * h);
  p.measurement_td_speed_mps = 15.0;                 // follows the slip noise, sigma_omega r / v
  EXPECT_DOUBLE_EQ(p.measurementFilterTime(7.5, h), 6.0 * h);
  EXPECT_EQ(p.measurementFilterTime(60.0, h), h);    // 0.75 h asked at 60 m/s: floored
}

TEST(ExtendedStateObserver, EstimatesAConstantUnknownDisturbance) {
  // Plant y'' = f + b0 u with f unknown and constant, u a known input (a stabilising feedback plus a
  // sine, so that y stays bounded and the test is about the observer, not about Euler's lag on a ramp);
  // the ESO's z3 converges to f.
  const double f = -3.0, b0 = 2.0, h = 0.001;
  // Gains placed for an observer bandwidth wo = 100 rad/s in fal's linear zone (|e| <= delta, where
  // fal(e, 0.5) = 10 e and fal(e, 0.25) = 31.6 e): beta01 = 3 wo, 10 beta02 = 3 wo^2, 31.6 beta03 = wo^3.
  const EsoGains gains{300.0, 3.0e3, 1.0e6 / 31.62, 0.01};
  ExtendedStateObserver eso;
  double y = 0.0, ydot = 0.0;
  const int fine = 10;
  for (int k = 0; k < 4000; ++k) {
    const double u = (-100.0 * y - 20.0 * ydot + 0.5 * std::sin(2.0 * k * h)) / b0;
    eso.step(y, b0 * u, gains, h);
    for (int i = 0; i < fine; ++i) {  // the plant, exactly enough (semi-implicit Euler at h/10)
      ydot += (h / fine) * (f + b0 * u);
      y += (h / fine) * ydot;
    }
  }
  EXPECT_NEAR(eso.z3, f, 0.01 * std::abs(f));
  EXPECT_NEAR(eso.z1, y, 1e-4);
  EXPECT_NEAR(eso.z2, ydot, 0.01);
}

TEST(FirstOrderEso, EstimatesAConstantUnknownDisturbanceAndFollowsItsStep) {
  // Plant y' = f + b0 u (the adrc_torque view of Eq. 16) with f unknown: z2 converges to f, and after f steps
  // (a drop in friction) it follows within a few observer time constants. Gains for a double pole at wo = 200 rad/s
  // in fal's linear zone (fal(e, 0.5) = 10 e for |e| <= delta): beta01 = 2 wo, 10 beta02 = wo^2.
  const double b0 = 2.0, h = 0.001, wo = 200.0;
  const double beta01 = 2.0 * wo, beta02 = wo * wo / 10.0, delta = 0.01;
  FirstOrderEso eso;
  double y = 0.0;
  double f = -3.0;
  auto run = [&](int samples) {
    for (int k = 0; k < samples; ++k) {
      const double u = (-50.0 * y + 0.2 * std::sin(3.0 * k * h)) / b0;  // f is not known to u
      eso.step(y, b0 * u, beta01, beta02, delta, h);
      y += h * (f + b0 * u);  // the plant, exact for a held u
    }
  };
  run(2000);
  EXPECT_NEAR(eso.z2, f, 0.01 * std::abs(f));
  EXPECT_NEAR(eso.z1, y, 1e-4);
  // The step: with a double pole at wo the estimate's error after a step decays as (1 + wo t) e^(-wo t), which is
  // under 2 % by t = 6/wo (30 ms here), 0.3 % by 8/wo; the discrete observer is a little slower than the continuous
  // one, so 2 % at 8/wo.
  f = 2.0;
  run(static_cast<int>(8.0 / wo / h));
  EXPECT_NEAR(eso.z2, f, 0.02 * 5.0);
  run(2000);
  EXPECT_NEAR(eso.z2, f, 0.01 * std::abs(f));
  // correct() then predict() is the same step.
  FirstOrderEso a, b;
  a.z1 = b.z1 = 0.3;
  a.z2 = b.z2 = -1.0;
  a.step(0.25, 0.7, beta01, beta02, delta, h);
  b.correct(0.25, beta01, beta02, delta, h);
  b.predict(0.7, h);
  EXPECT_EQ(a.z1, b.z1);
  EXPECT_EQ(a.z2, b.z2);
}

}  // namespace
}  // namespace lgsim::adrc
