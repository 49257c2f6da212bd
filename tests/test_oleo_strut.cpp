// The oleo strut law (gear_dynamics/oleo_strut.hpp, spec 1 and 10) against hand computations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gear_dynamics/oleo_strut.hpp"

namespace lgsim {
namespace {

OleoStrutParams mainLeg() {
  OleoStrutParams p;
  p.gas_preload_Pa = 2.5e6;
  p.piston_area_m2 = 0.010;
  p.gas_volume_m3 = 3.0e-3;
  p.polytropic_exponent = 1.1;
  p.orifice_compression_N_per_mps2 = 8000;
  p.orifice_rebound_N_per_mps2 = 16000;
  p.linear_damping_Nspm = 30000;
  p.stroke_max_m = 0.25;
  return p;
}

TEST(OleoStrut, MatchesTheSpecLawAtRandomStatesInsideTheTravel) {
  const OleoStrutParams p = mainLeg();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> stroke(0.0, p.stroke_max_m), rate(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const double s = stroke(rng), sd = rate(rng);
    const double gas = 2.5e6 * 0.010 * std::pow(3.0e-3 / (3.0e-3 - 0.010 * s), 1.1);
    const double cq = sd >= 0 ? 8000.0 : 16000.0;
    const double expected = std::max(gas + cq * sd * std::abs(sd) + 30000.0 * sd, 0.0);
    const OleoStrutForce f = calcOleoStrutForce(p, s, sd);
    EXPECT_NEAR(f.total_N, expected, 1e-9 * std::abs(expected) + 1e-9);
    EXPECT_GE(f.total_N, 0.0);
    EXPECT_GE(f.dissipated_W, -1e-9);
    // Power balance: F s_dot = d(PE)/dt + dissipated.
    EXPECT_NEAR(f.total_N * sd, gas * sd + f.dissipated_W, 1e-6 * std::abs(gas * sd) + 1e-9);
  }
}

TEST(OleoStrut, EndStopsAreTheSpecPenaltyAndTheExtensionStopHoldsTheWheel) {
  const OleoStrutParams p = mainLeg();
  const double gas_full = oleoGasForce(p, p.stroke_max_m);
  // 1 cm beyond full compression, closing at 0.1 m/s: 5e7 * 0.01 + 5e4 * 0.1 on top of the fluid.
  const OleoStrutForce c = calcOleoStrutForce(p, p.stroke_max_m + 0.01, 0.0);
  EXPECT_NEAR(c.total_N, gas_full + 5e7 * 0.01, 1e-6);
  // 1 mm beyond full extension at rest: the stop pulls the strut back with 5e7 * 1e-3 minus the preload.
  const OleoStrutForce e = calcOleoStrutForce(p, -1e-3, 0.0);
  EXPECT_NEAR(e.total_N, 2.5e6 * 0.010 - 5e7 * 1e-3, 1e-6);
}

TEST(OleoStrut, PotentialEnergyIsTheIntegralOfTheConservativeForce) {
  const OleoStrutParams p = mainLeg();
  // Points away from the kinks at 0 and at the stroke.
  for (double s : {-2e-3, 1e-3, 0.05, 0.146, 0.24, 0.252}) {
    const double ds = 1e-6;
    const double dE = (oleoStrutPotentialEnergy(p, s + ds) - oleoStrutPotentialEnergy(p, s - ds)) / (2 * ds);
    EXPECT_NEAR(dE, calcOleoStrutForce(p, s, 0.0).total_N, 1e-4 * std::abs(dE) + 1e-3) << "s = " << s;
  }
}

TEST(OleoStrut, StaticStrokeInvertsTheGasLaw) {
  const OleoStrutParams p = mainLeg();
  for (double F : {30e3, 52e3, 63.8e3, 100e3}) {
    const double s = oleoStaticStroke(p, F);
    EXPECT_NEAR(oleoGasForce(p, s), F, 1e-6 * F);
  }
  EXPECT_EQ(oleoStaticStroke(p, 1e3), 0.0);
}

TEST(OleoStrut, AHangingStrutRestsOnItsExtensionStopWithNoNetForce) {
  const OleoStrutParams p = mainLeg();
  const double s = oleoHangingStroke(p);
  EXPECT_NEAR(s, -2.5e6 * 0.010 / 5e7, 1e-15);  // -p0 A / k_stop: half a millimetre beyond full extension
  EXPECT_NEAR(calcOleoStrutForce(p, s, 0.0).total_N, 0.0, 1e-9);
  // The same for the planar model's lumped strut (n legs in parallel).
  EXPECT_NEAR(oleoHangingStroke(p.lumped(2)), s, 1e-15);
}

}  // namespace
}  // namespace lgsim
