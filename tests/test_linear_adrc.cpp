// Linear ADRC (Gao's bandwidth form): the closed-loop poles of the linearised, sampled loop (ESO + PD law +
// the double integrator y'' = b0 u held over each sample) are those the two bandwidths place: a double pole
// at -wc (the law) and a triple pole at -wo (the ESO), in the limit of a short sample (s = ln(z) / h).
// The matrix of the loop is taken from the code itself, column by column, and its eigenvalues found with Eigen.
// At the controller's own h = 1 ms the sampled loop departs from that (wo h = 0.4: explicit Euler and the
// held input move the poles, e.g. to z = 0.49 +- 0.31i for wo = 400): there it is only required to be stable.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>
#include <algorithm>

#include "controller/linear_adrc.hpp"

namespace lgsim {
namespace {

constexpr double kB0 = 0.35 / (3.6 * 72.0);  // r / (Jw v) at 72 m/s

/// One sample of the loop from state (y, y', z1, z2, z3), in the order of LinearAdrcController.
Eigen::Matrix<double, 5, 1> loopStep(const Eigen::Matrix<double, 5, 1>& x, double wo, double wc, double kH) {
  LinearEso eso{x[2], x[3], x[4]};
  const double u = (linearAdrcLaw(0.0, eso, wc) - eso.z3) / kB0;
  const double y = x[0], ydot = x[1];
  Eigen::Matrix<double, 5, 1> next;
  next[0] = y + kH * ydot + 0.5 * kH * kH * kB0 * u;  // exact for u held over the sample
  next[1] = ydot + kH * kB0 * u;
  eso.step(y, kB0 * u, wo, kH);
  next[2] = eso.z1;
  next[3] = eso.z2;
  next[4] = eso.z3;
  return next;
}

Eigen::VectorXcd loopEigenvalues(double wo, double wc, double h) {
  Eigen::Matrix<double, 5, 5> A;
  for (int j = 0; j < 5; ++j) A.col(j) = loopStep(Eigen::Matrix<double, 5, 1>::Unit(j), wo, wc, h);
  return A.eigenvalues();
}

TEST(LinearAdrc, ClosedLoopPolesMatchTheChosenBandwidths) {
  // A repeated pole is ill-conditioned: the O(h) mismatch between the held-input plant and the Euler ESO
  // splits the triple pole by about wo (wo h)^(1/3) (15 % at h = 10 us). The symmetric functions of each
  // cluster are well-conditioned, so the test checks those: mean and geometric mean of the two slow poles
  // equal -wc, of the three fast ones -wo, within 1 %; the split itself stays below 25 %.
  const double h = 1e-5;
  for (auto [wo, wc] : {std::pair{400.0, 50.0}, std::pair{150.0, 25.0}, std::pair{600.0, 70.0}}) {
    const Eigen::VectorXcd z = loopEigenvalues(wo, wc, h);
    std::vector<std::complex<double>> poles;
    for (int i = 0; i < 5; ++i) poles.push_back(std::log(z[i]) / h);
    std::sort(poles.begin(), poles.end(), [](auto a, auto b) { return std::abs(a) < std::abs(b); });
    auto checkCluster = [&](std::size_t first, std::size_t count, double w) {
      std::complex<double> sum = 0.0, product = 1.0;
      for (std::size_t i = first; i < first + count; ++i) {
        sum += poles[i];
        product *= poles[i];
        EXPECT_LT(std::abs(poles[i] + w), 0.25 * w) << "pole " << poles[i] << " far from -" << w;
      }
      const std::complex<double> mean = sum / static_cast<double>(count);
      EXPECT_NEAR(mean.real(), -w, 0.01 * w);
      EXPECT_NEAR(mean.imag(), 0.0, 0.01 * w);
      EXPECT_NEAR(std::pow(std::abs(product), 1.0 / count), w, 0.01 * w);
    };
    checkCluster(0, 2, wc);
    checkCluster(2, 3, wo);
  }
}

TEST(LinearAdrc, SampledLoopAtOneMillisecondIsStableForTheDefaults) {
  const LadrcParams defaults;
  const Eigen::VectorXcd z = loopEigenvalues(defaults.observer_bandwidth_radps, defaults.controller_bandwidth_radps, 1e-3);
  for (int i = 0; i < 5; ++i) EXPECT_LT(std::abs(z[i]), 1.0) << z[i];
}

}  // namespace
}  // namespace lgsim
