// The linearised ADRC closed loop (controller/adrc_linearisation.hpp) and `lgsim stability`
// (scenarios/run/stability_grid.hpp): closed forms of the plant and the tracking differentiator, a gain set that
// must be unstable, the shipped defaults over the grid, the command's exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "controller/adrc_linearisation.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "scenarios/run/stability_grid.hpp"
#include "scenarios/run/tuning_objective.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

SlipLoopPoint point(double v, double slip, bool relaxation) {
  SlipLoopPoint p;
  findNamedCondition("dry", p.tire);
  p.speed_mps = v;
  p.slip = slip;
  p.load_N = 55e3;
  p.relaxation = relaxation;
  p.valve = referenceAircraft().brake;
  return p;
}

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<std::complex<double>> z;
  for (int i = 0; i < es.eigenvalues().size(); ++i) z.push_back(es.eigenvalues()(i));
  return z;
}

TEST(AdrcLinearisation, TheOpenLoopWheelSlipPoleIsTheClosedForm) {
  // Instantaneous slip: J d(omega)/dt = -(Bw + mu'(s) Fz r^2 / v) d(omega) - Kb d(P), tau d(P)/dt = -d(P) + u;
  // the matrix is triangular, so its poles are s1 = -(Bw + mu' Fz r^2 / v) / J and s2 = -1/tau.
  for (double slip : {0.05, 0.30}) {
    const SlipLoopPoint p = point(30.0, slip, false);
    const WheelSlipPlant m = wheelSlipPlant(p);
    const double s1 = -(p.bearing_damping_Nms + p.tire.dMuDSlip(slip) * p.load_N * p.radius_m * p.radius_m / p.speed_mps) /
                      p.inertia_kgm2;
    std::vector<double> re;
    for (auto z : eigenvalues(m.A)) re.push_back(z.real());
    std::sort(re.begin(), re.end());
    std::vector<double> want{s1, -1.0 / p.valve.lag_s};
    std::sort(want.begin(), want.end());
    EXPECT_NEAR(re[0], want[0], 1e-9 * std::abs(want[0]));
    EXPECT_NEAR(re[1], want[1], 1e-9 * std::abs(want[1]));
    // Below the peak slip the tire stabilises the wheel; beyond it the wheel runs away (the anti-skid problem).
    EXPECT_EQ(s1 < 0.0, slip < p.tire.peakSlip());
  }
}

TEST(AdrcLinearisation, TheRelaxedWheelHasTheTraceAndDeterminantOfItsTwoByTwoBlock) {
  // (omega, kappa) block [[-Bw/J, mu' Fz r/J], [-r/sigma, -v/sigma]]; the valve pole -1/tau apart.
  const SlipLoopPoint p = point(20.0, 0.08, true);
  const double J = p.inertia_kgm2, s = p.relaxation_length_m, r = p.radius_m, v = p.speed_mps;
  const double dmu = p.tire.dMuDSlip(p.slip);
  const double trace = -p.bearing_damping_Nms / J - v / s;
  const double det = p.bearing_damping_Nms * v / (J * s) + dmu * p.load_N * r * r / (J * s);
  std::complex<double> sum = 0.0, prod = 1.0;
  int found_valve = 0;
  for (auto z : eigenvalues(wheelSlipPlant(p).A)) {
    if (std::abs(z - std::complex<double>(-1.0 / p.valve.lag_s, 0.0)) < 1e-9 && found_valve == 0) {
      ++found_valve;
      continue;
    }
    sum += z;
    prod *= z;
  }
  EXPECT_EQ(found_valve, 1);
  EXPECT_NEAR(sum.real(), trace, 1e-9 * std::abs(trace));
  EXPECT_NEAR(prod.real(), det, 1e-9 * std::abs(det));
}

TEST(AdrcLinearisation, TheTrackingDifferentiatorIsDeadbeatAtH0EqualToH) {
  // Near the origin fhan = -(x1 + 2 h0 x2) / h0^2: with h0 = h the matrix [[1, h], [-1/h, -1]] has trace 0 and
  // determinant 0 (both eigenvalues 0); with h0 = 2h, [[1, h], [-1/(4h), 0]] gives (z - 1/2)^2.
  const double h = 1e-3;
  const Eigen::Matrix2d T1 = linearisedTrackingDifferentiator(h, h);
  EXPECT_NEAR(T1.trace(), 0.0, 1e-12);
  EXPECT_NEAR(T1.determinant(), 0.0, 1e-12);
  const Eigen::Matrix2d T2 = linearisedTrackingDifferentiator(h, 2 * h);
  EXPECT_NEAR(T2.trace(), 1.0, 1e-12);
  EXPECT_NEAR(T2.determinant(), 0.25, 1e-12);
  // The differentiator runs open loop on its reference: its eigenvalues are the closed loop's too.
  AdrcParams g;
  g.h0_s = 2 * h;
  ControllerContext ctx;
  ctx.brake = referenceAircraft().brake;
  const LinearisedLoop loop = linearisedAdrcLoop(g, ctx, point(40.0, 0.117, true));
  int near_half = 0;
  for (auto z : eigenvalues(loop.A)) near_half += std::abs(z - 0.5) < 1e-4;
  EXPECT_EQ(near_half, 2);
  EXPECT_EQ(loop.delay_samples, 5);
}

TEST(AdrcLinearisation, TheNoiseFollowingMeasurementFilterIsTheConstantOneAtItsSpeedsFilterTime) {
  // measurement_td_speed_mps v_f: h0(v) = max(h, h0 v_f / v). At each speed the loop must be the constant filter's
  // with that h0 (the same matrix); the filter adds its two states to the loop.
  AdrcParams follows;
  follows.measurement_td_h0_s = 0.003;
  follows.measurement_td_speed_mps = 20.0;
  ControllerContext ctx;
  ctx.brake = referenceAircraft().brake;
  const double h = ctx.sample_time_s;
  const LinearisedLoop none = linearisedAdrcLoop(AdrcParams{}, ctx, point(10.0, 0.117, true));
  for (const double v : {10.0, 40.0, 70.0}) {
    AdrcParams constant;
    constant.measurement_td_h0_s = std::max(h, 0.003 * 20.0 / v);
    const LinearisedLoop a = linearisedAdrcLoop(follows, ctx, point(v, 0.117, true));
    const LinearisedLoop b = linearisedAdrcLoop(constant, ctx, point(v, 0.117, true));
    ASSERT_EQ(a.A.rows(), b.A.rows());
    EXPECT_EQ((a.A - b.A).cwiseAbs().maxCoeff(), 0.0) << v;
    EXPECT_EQ(a.A.rows(), none.A.rows() + 2);
  }
  EXPECT_DOUBLE_EQ(follows.measurementFilterTime(10.0, h), 0.006);
  EXPECT_DOUBLE_EQ(follows.measurementFilterTime(70.0, h), h);  // 0.86 ms would be below the sample time
  EXPECT_EQ(AdrcParams{}.measurementFilterTime(10.0, h), 0.0);
}

TEST(AdrcLinearisation, AnObserverFasterThanTheSampleRateIsUnstable) {
  // beta01 h = 50: the explicit-Euler ESO's own pole 1 - h beta01 lies far outside the unit circle.
  AdrcParams bad;
  bad.beta01 = 5e4;
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  const StabilityReport r = stabilityGrid(sc, bad, stabilitySpeedGrid());
  EXPECT_FALSE(r.stable());
  EXPECT_GT(r.worst_radius, 10.0);
  EXPECT_EQ(r.points.size(), 3 * stabilitySpeedGrid().size());
}

TEST(AdrcLinearisation, TheShippedDefaultsAreUnstableInTheLinearZoneOfTheirOwnDiscreteObserver) {
  // Reported, not hidden (issue 10 item 5): with the shipped gains (controller/adrc.hpp = adrc_default.yaml) the
  // explicit-Euler ESO of Eq. 18 in fal's linear zone, I + h [[-b01, 1, 0], [-b02', 0, 1], [-b03', 0, 0]] with
  // b02' = beta02 / delta^0.5 and b03' = beta03 / delta^0.75, has a complex pair outside the unit circle
  // (|z| 1.053, 111 Hz), and it is the closed loop's dominant mode at every grid point, on the peak slip and on
  // slip_ref alike (the plant's slope barely moves it). In the nonlinear loop fal's falling gain beyond |e| = delta
  // bounds it: a run on dry holds a 105 Hz ripple of the command (6.0-7.2 MPa) with the slip within 0.1000 +- 0.0005.
  const AdrcParams g;  // the shipped defaults
  const double h = 1e-3;
  Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  const double b02 = g.beta02 / std::sqrt(g.delta), b03 = g.beta03 / std::pow(g.delta, 0.75);
  E(0, 0) -= h * g.beta01;
  E(0, 1) += h;
  E(1, 0) -= h * b02;
  E(1, 2) += h;
  E(2, 0) -= h * b03;
  const double observer = spectralRadius(E);
  EXPECT_GT(observer, 1.0);
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  for (OperatingSlip at : {OperatingSlip::Peak, OperatingSlip::Reference}) {
    const StabilityReport r = stabilityGrid(sc, g, stabilitySpeedGrid(), at);
    EXPECT_FALSE(r.stable());
    for (const StabilityPoint& p : r.points) {
      // Not equal: the ESO is fed the torque rate of the sample before the one it steps over (controller/adrc.cpp),
      // which couples its error to the loop; the closed loop's radius lies within 2e-3 of the observer's alone.
      EXPECT_NEAR(p.radius_relaxed, observer, 2e-3) << p.runway << " " << p.speed_mps;
      EXPECT_GT(p.radius_relaxed, 1.05);
      EXPECT_NEAR(p.frequency_relaxed_Hz, 110.7, 0.5) << p.runway << " " << p.speed_mps;
    }
  }
}

TEST(AdrcLinearisation, AFasterObserverWithSlowerTrackingIsStableAtEveryGridPoint) {
  // beta01 1000 moves the observer's pair inside (|z| about 0.7); k1 300, k2 1000 then damp the tracking loop
  // through the valve's delay and lag: the verdict's stable branch. (It is not a good anti-skid: too slow to hold
  // the mixed runway's switches; linear stability is necessary, not sufficient.)
  AdrcParams g;
  g.beta01 = 1000.0;
  g.k1 = 300.0;
  g.k2 = 1000.0;
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  const StabilityReport r = stabilityGrid(sc, g, stabilitySpeedGrid());
  EXPECT_TRUE(r.stable());
  EXPECT_LT(r.worst_radius, 0.999);
}

TEST(AdrcLinearisation, TheTuningStabilityTermIsTheStepAndSlopeOfTheGridRadius) {
  // The tuner's stability term (scenarios/run/tuning_objective.hpp): P (1 + 100 (|z|max - (1 - margin))) above the
  // margin, 0 below it, with |z|max the `lgsim stability` grid's over the first scenario's plant.
  AdrcParams stable_gains;
  stable_gains.beta01 = 1000.0;
  stable_gains.k1 = 300.0;
  stable_gains.k2 = 1000.0;
  const AdrcParams unstable_gains;  // see TheShippedDefaults... above: beta01 402 with these beta02, beta03
  const auto position = [](const AdrcParams& g) {
    return std::vector<double>{std::log10(g.k1), std::log10(g.k2), std::log10(g.beta01), std::log10(g.beta02),
                               std::log10(g.beta03)};
  };
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  TuningObjectiveSettings s;
  s.log_scale = true;
  s.stability_penalty = 10.0;
  for (double margin : {0.0, 0.05}) {
    s.stability_margin = margin;
    const TuningObjective objective({sc}, s);
    for (const AdrcParams& g : {stable_gains, unstable_gains}) {
      // The position holds log10 of the gains: the grid at the gains the objective reads back from it.
      const double radius = stabilityGrid(sc, objective.paramsFor(position(g)), stabilitySpeedGrid()).worst_radius;
      EXPECT_NEAR(radius, stabilityGrid(sc, g, stabilitySpeedGrid()).worst_radius, 1e-6);
      EXPECT_EQ(objective.stabilityRadius(position(g)), radius);
      const double excess = radius - (1.0 - margin);
      const double expected = excess > 0.0 ? 10.0 * (1.0 + 100.0 * excess) : 0.0;
      EXPECT_NEAR(objective.stabilityPenalty(position(g)), expected, 1e-9) << g.beta01 << " margin " << margin;
      // operator() is the landings' combination plus the term.
      const std::vector<TuningCaseResult> cases = {TuningCaseResult{2.5}};
      EXPECT_NEAR(objective.fitness(position(g), cases), 2.5 + expected, 1e-9);
    }
    EXPECT_GT(objective.stabilityPenalty(position(unstable_gains)), 10.0);
  }
  // Off: no term, whatever the gains.
  s.stability_penalty = 0.0;
  EXPECT_EQ(TuningObjective({sc}, s).stabilityPenalty(position(unstable_gains)), 0.0);
  // The stable set's margin is small (0.0104: |z|max 0.98963): a 0.05 margin makes it pay, 0 does not.
  s.stability_penalty = 10.0;
  s.stability_margin = 0.0;
  EXPECT_EQ(TuningObjective({sc}, s).stabilityPenalty(position(stable_gains)), 0.0);
  s.stability_margin = 0.05;
  EXPECT_GT(TuningObjective({sc}, s).stabilityPenalty(position(stable_gains)), 10.0);
}

}  // namespace
}  // namespace lgsim
