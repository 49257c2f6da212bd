// The linearised ADRC closed loops (controller/adrc_linearisation.hpp, adrc_torque_linearisation.hpp) and
// `lgsim stability` (scenarios/run/stability_grid.hpp): closed forms of the plant, the tracking differentiator and
// the torque form's slip loop, gain sets that must be unstable, the shipped defaults over the grid, the command's
// exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <deque>

#include "controller/adrc_linearisation.hpp"
#include "controller/adrc_torque_linearisation.hpp"
#include "controller/sensors.hpp"
#include "controller/valve_model.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "scenarios/run/robustness_set.hpp"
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
  const Eigen::VectorXcd e = balancedEigenvalues(A);
  return {e.data(), e.data() + e.size()};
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
  // With L = sigma + tau_c v and g = mu' Fz r / J, (M3c) gives the (omega, kappa) block
  // [[-Bw/J - g tau_c r / L, g (1 - tau_c v / L)], [-r/L, -v/L]]: trace -Bw/J - g tau_c r / L - v / L and determinant
  // (Bw v / J + mu' Fz r^2 / J) / L; tau_c = 0 is (M3). The valve pole -1/tau apart.
  for (double tau_c : {0.0, kDefaultCarcassDampingTime_s}) {
    SlipLoopPoint p = point(20.0, 0.08, true);
    p.carcass_damping_time_s = tau_c;
    const double J = p.inertia_kgm2, r = p.radius_m, v = p.speed_mps;
    const double L = p.relaxation_length_m + tau_c * v;
    const double dmu = p.tire.dMuDSlip(p.slip);
    const double g = dmu * p.load_N * r / J;
    const double trace = -p.bearing_damping_Nms / J - g * tau_c * r / L - v / L;
    const double det = (p.bearing_damping_Nms * v / J + dmu * p.load_N * r * r / J) / L;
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

// The torque form (adrc_torque): its loop in slip coordinates, lambda_{k+1} - lambda_k = h (b0 Tb + f), holds b0 =
// r / (Jw v) on both sides, so the speed drops out wherever the tire's slope does.

ControllerContext nominalContext() {
  ControllerContext ctx;
  ctx.brake = referenceAircraft().brake;
  return ctx;
}

bool hasEigenvalue(const Eigen::MatrixXd& A, double z, double tol) {
  for (auto e : eigenvalues(A))
    if (std::abs(e - std::complex<double>(z, 0.0)) < tol) return true;
  return false;
}

TEST(AdrcTorqueLinearisation, AtThePeakSlipTheScheduledB0MakesItTheSameLoopAtEverySpeed) {
  // Instantaneous slip at lambda* (mu' = 0): d(lambda) = -r d(omega) / v obeys d(lambda)' = -(Bw/J) d(lambda) +
  // (r / (J v)) Kb d(P), and the law sends Kb d(P) = (u0 - z2) / b0 with the same r / (J v): the loop in slip
  // coordinates has no v in it, so every speed and runway gives the same eigenvalues (up to rounding, with the
  // matrix balanced before the eigen-solver: balancedEigenvalues).
  const ControllerContext ctx = nominalContext();
  const AdrcTorqueParams g;  // the shipped defaults
  SlipLoopPoint ref = point(40.0, 0.0, false);
  ref.slip = ref.tire.peakSlip();
  const double radius = linearisedAdrcTorqueLoop(g, ctx, ref).spectral_radius;
  for (const char* runway : {"dry", "wet", "ice"}) {
    for (double v : {4.0, 20.0, 72.0}) {
      SlipLoopPoint p = point(v, 0.0, false);
      findNamedCondition(runway, p.tire);
      p.slip = p.tire.peakSlip();
      p.load_N = 40e3;
      EXPECT_NEAR(linearisedAdrcTorqueLoop(g, ctx, p).spectral_radius, radius, 1e-9) << runway << " " << v;
      // With the relaxation-length tire the slip state feeds nothing back at mu' = 0: its own pole exp(-h v / L),
      // L = sigma + tau_c v (M3c), is one of the loop's.
      p.relaxation = true;
      const double L = p.relaxation_length_m + p.carcass_damping_time_s * v;
      EXPECT_TRUE(hasEigenvalue(linearisedAdrcTorqueLoop(g, ctx, p).A, std::exp(-ctx.sample_time_s * v / L), 1e-6))
          << runway << " " << v;
    }
  }
}

TEST(AdrcTorqueLinearisation, TheLinearisedCopyIsTheValveCopyTheControllerRuns) {
  // The copy integrates the lag in explicit-Euler sub-steps (controller/valve_model.cpp); over one sample with a
  // command held its pressure moves by (1 - f) of the gap, f = valveCopyLagFactor (not exp(-h / tau)).
  const BrakeActuatorParams valve = referenceAircraft().brake;
  BrakeActuatorParams no_delay = valve;
  no_delay.delay_s = 0.0;
  ValveModelCopy copy(no_delay);
  copy.reset(0.0);
  const double h = 1e-3, command = 2e6;  // within the rate limit: 2 MPa x (1 - f) / h is about 130 MPa/s
  (void)copy.applyAndAdvance(0.0, command, h);
  EXPECT_NEAR(copy.pressure(), (1.0 - valveCopyLagFactor(no_delay, h)) * command, 1e-9 * command);
  EXPECT_EQ(valveCopySubsteps(valve, h), 2);  // tau / 20 = 0.75 ms
}

/// Runs the controller itself (with its sensor model, no noise) on the discretised linear plant: settles at the
/// operating point, then returns the wheel-speed deviation over `samples` samples after a kick of d(omega) = eps.
std::vector<double> controllerResponse(const AdrcTorqueParams& g, const ControllerContext& ctx, const SlipLoopPoint& p,
                                       int samples, double eps) {
  SlipLoopPoint plant_point = p;
  plant_point.transducer_lag_s = 0.0;  // the sensor model has the transducer
  const DiscreteWheelSlipPlant plant = discretise(wheelSlipPlant(plant_point), ctx.sample_time_s);
  const int ip = p.relaxation ? 2 : 1;
  const double h = ctx.sample_time_s, v = p.speed_mps;
  const int nd = static_cast<int>(std::lround(p.valve.delay_s / h));
  SensorSettings settings;
  settings.ideal = false;
  settings.latency_s = p.sensor_latency_s;
  settings.pressure_lag_s = p.transducer_lag_s;
  settings.pressure_noise_Pa = 0.0;
  settings.pressure_quantum_Pa = 0.0;
  SensorModel sensors(settings);
  AdrcTorqueController controller(g, ctx);
  const double P_star = 5e6, omega_star = v * (1.0 - ctx.slip_ref) / ctx.wheel_radius_m, pilot = 10e6;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(plant.Phi.rows());
  std::deque<double> line(static_cast<std::size_t>(nd), 0.0);  // command deviations, newest first
  const auto truth = [&](double t) {
    PlantTruth tr;
    tr.t_s = t;
    tr.speed_mps = v;
    tr.wheel_omega_radps = omega_star + x(0);
    tr.brake_pressure_Pa = P_star + x(ip);
    return tr;
  };
  const auto input = [&](double t) {
    ControllerInput in;
    in.t_s = t;
    in.pilot_pressure_Pa = pilot;
    in.sensors = sensors.measure(truth(t), ctx.wheel_radius_m);
    return in;
  };
  controller.reset(input(0.0));
  long k = 1;
  const auto tick = [&] {
    const double command = std::clamp(controller.update(input(k * h)), 0.0, pilot);
    controller.onCommandApplied(command);
    const double at_valve = nd == 0 ? command - P_star : line.back();
    x = plant.Phi * x + plant.Gamma * at_valve;
    if (nd > 0) {
      line.push_front(command - P_star);
      line.pop_back();
    }
    ++k;
  };
  for (int i = 0; i < 40000; ++i) tick();  // 40 s: the observer's integral finds P*
  x(0) += eps;
  std::vector<double> out;
  for (int i = 0; i < samples; ++i) {
    tick();
    out.push_back(x(0));
  }
  return out;
}

TEST(AdrcTorqueLinearisation, TheLinearisedLoopIsTheControllersOwnSmallSignalResponse) {
  // The matrix is built from a transcription of the controller's update; here the controller itself, with the
  // sensor model's latency and transducer, runs on the same discretised plant: after a kick of 1e-3 rad/s the wheel
  // speed must follow A^k x0 over 0.4 s, for each feed, with and without latency (1.4 ms: two samples, the sensor
  // hands over the newest reading at least that old) and with a controller radius that is not the plant's.
  // What may differ: for (c) the sensor model's own discretisation of the transducer's lag against the exact one
  // here (at this kick fal and fhan stay in their linear zones).
  for (const EsoFeed feed : {EsoFeed::SaturatedRate, EsoFeed::ValveModel, EsoFeed::MeasuredPressure}) {
    for (const double latency : {0.0, 0.0014}) {
      AdrcTorqueParams g;
      g.eso_feed = feed;
      // With (a) the shipped gains are unstable here (|z| 1.12: the ESO cannot see the valve, README "The ADRC with
      // the torque as its input"); the comparison needs a loop that settles, so (a) runs the tuning's first guesses.
      if (feed == EsoFeed::SaturatedRate) {
        g.k1 = 3.0;
        g.k2 = 0.0;
        g.beta01 = 300.0;
        g.beta02 = 3000.0;
      }
      ControllerContext ctx = nominalContext();
      ctx.slip_ref = 0.08;
      ctx.wheel_radius_m = 0.355;
      SlipLoopPoint p = point(40.0, 0.0, true);
      p.load_N = 50e3;
      p.radius_m = 0.35;
      p.measurement_radius_m = ctx.wheel_radius_m;
      p.sensor_latency_s = latency;
      p.transducer_lag_s = 0.002;
      // The plant's slip at the controller's equilibrium reading slip_ref (1 - omega r_c / v = slip_ref).
      p.slip = 1.0 - (1.0 - ctx.slip_ref) * p.radius_m / ctx.wheel_radius_m;
      const LinearisedLoop loop = linearisedAdrcTorqueLoop(g, ctx, p);
      ASSERT_LT(loop.spectral_radius, 1.0) << toString(feed);
      const double eps = 1e-3;
      const std::vector<double> real = controllerResponse(g, ctx, p, 400, eps);
      Eigen::VectorXd xl = Eigen::VectorXd::Zero(loop.A.rows());
      xl(0) = eps;
      double worst = 0.0, peak = 0.0;
      for (const double r : real) {
        xl = loop.A * xl;
        worst = std::max(worst, std::abs(r - xl(0)));
        peak = std::max(peak, std::abs(xl(0)));
      }
      // (a), (b): 3e-11 (rounding: the transcription is exact); (c): 3e-4, the sensor model's transducer is
      // stepped once a sample where the linearisation integrates its lag exactly.
      const double tol = feed == EsoFeed::MeasuredPressure ? 1e-3 : 1e-8;
      EXPECT_LT(worst / peak, tol) << toString(feed) << " latency " << latency;
    }
  }
}

TEST(AdrcTorqueLinearisation, TheSlipLoopTurnsUnstableAtTheContinuousLoopsPhaseCrossoverGain) {
  // At lambda* with k2 = 0 and the observer exact, the slip loop is d(lambda)' = valve(-k1' d(lambda)), k1' = k1 /
  // delta^(1 - alpha1): open loop L(s) = k1' e^(-s d) / (s (1 + s tau)). It loses stability where its phase is -180
  // deg at |L| = 1: atan(w tau) + w d = pi/2, k1'_crit = w sqrt(1 + (w tau)^2). The sampled loop adds the zero-order
  // hold's half sample to d and the observer's lag, so its critical gain lies between the closed form at d + h/2 and
  // at d. Bisection on k1 for |z|max = 1. The wheel-speed sensor's latency is more delay in the same loop, d = valve
  // delay + latency, but it costs more than that: the observer then pairs an old slip with the torque of now, so it
  // is no longer exact and its own error enters the loop. With 2 ms the critical k1 is 41.1, under even the closed
  // form at d + h/2 (45.4): only the upper bound holds.
  const ControllerContext ctx = nominalContext();
  const double h = ctx.sample_time_s;
  for (double latency : {0.0, 0.002}) {
    SlipLoopPoint p = point(40.0, 0.0, false);
    p.slip = p.tire.peakSlip();
    p.sensor_latency_s = latency;
    // The plant's lag such that its exact factor over a sample is the copy's (valveCopyLagFactor): the observer is
    // then exact, as the closed form assumes.
    p.valve.lag_s = -h / std::log(valveCopyLagFactor(ctx.brake, h));
    AdrcTorqueParams g;
    g.k2 = 0.0;
    const double tau = p.valve.lag_s, d = p.valve.delay_s + latency;
    const auto closed_form_k1 = [&](double delay) {
      double lo = 1.0, hi = M_PI / (2.0 * delay);  // atan(w tau) + w delay rises from 0 past pi/2 on (0, pi/(2 delay)]
      for (int i = 0; i < 100; ++i) {
        const double w = 0.5 * (lo + hi);
        (std::atan(w * tau) + w * delay < M_PI / 2 ? lo : hi) = w;
      }
      return lo * std::sqrt(1.0 + lo * tau * lo * tau) * std::pow(g.delta, 1.0 - g.alpha1);
    };
    double lo = 1.0, hi = 500.0;
    for (int i = 0; i < 60; ++i) {
      g.k1 = 0.5 * (lo + hi);
      (linearisedAdrcTorqueLoop(g, ctx, p).spectral_radius < 1.0 ? lo : hi) = g.k1;
    }
    if (latency == 0.0) EXPECT_GT(lo, closed_form_k1(d + 0.5 * h));
    EXPECT_LT(lo, closed_form_k1(d)) << latency;
    // The shipped k1 (43.5) keeps a gain margin below it without latency: the dominant mode (14 Hz, |z| 0.991)
    // is this loop.
    if (latency == 0.0) EXPECT_LT(AdrcTorqueParams{}.k1, 0.8 * lo);
  }
}

TEST(AdrcTorqueLinearisation, TheSensorLatencyIsALineOfPastSlipsTheControllerReads) {
  // ceil(latency / h) more states (what the loop reads is checked against the sensor model in
  // TheLinearisedLoopIsTheControllersOwnSmallSignalResponse).
  const ControllerContext ctx = nominalContext();
  SlipLoopPoint p = point(40.0, 0.1, true);
  const LinearisedLoop none = linearisedAdrcTorqueLoop(AdrcTorqueParams{}, ctx, p);
  p.sensor_latency_s = 0.0004;  // any latency: the reading of the sample before at least
  EXPECT_EQ(linearisedAdrcTorqueLoop(AdrcTorqueParams{}, ctx, p).A.rows(), none.A.rows() + 1);
  p.sensor_latency_s = 0.001;
  EXPECT_EQ(linearisedAdrcTorqueLoop(AdrcTorqueParams{}, ctx, p).A.rows(), none.A.rows() + 1);
  p.sensor_latency_s = 0.002;
  EXPECT_EQ(linearisedAdrcTorqueLoop(AdrcTorqueParams{}, ctx, p).A.rows(), none.A.rows() + 2);
  EXPECT_EQ(linearisedAdrcLoop(AdrcParams{}, ctx, p).A.rows(), linearisedAdrcLoop(AdrcParams{}, ctx, point(40.0, 0.1, true)).A.rows() + 2);
}

TEST(AdrcTorqueLinearisation, TheValveCornersAreTheEdgesOfTheRobustnessBoxAndTheWorstCoversThemAll) {
  const RobustnessSetBounds& b = robustnessSetBounds();
  const std::vector<ValveCorner> corners = robustnessValveCorners();
  ASSERT_EQ(corners.size(), 12u);
  for (const ValveCorner& c : corners) {
    EXPECT_TRUE(c.delay_s == b.valve_delay_s.lo || c.delay_s == b.valve_delay_s.hi);
    EXPECT_TRUE(c.lag_s == b.valve_lag_s.lo || c.lag_s == b.valve_lag_s.hi ||
                c.lag_s == 0.5 * (b.valve_lag_s.lo + b.valve_lag_s.hi));
    EXPECT_TRUE(c.torque_gain_scale == b.torque_gain_scale.lo || c.torque_gain_scale == b.torque_gain_scale.hi);
    EXPECT_EQ(c.sensor_latency_s, b.sensor_latency_s.hi);
  }
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  const LoopLinearisation loop = [](const ControllerContext& ctx, const SlipLoopPoint& p) {
    return linearisedAdrcTorqueLoop(AdrcTorqueParams{}, ctx, p);
  };
  std::vector<double> per_corner;
  const StabilityReport all = stabilityOverValveCorners(sc, loop, stabilitySpeedGrid(), OperatingSlip::Peak, &per_corner);
  ASSERT_EQ(per_corner.size(), corners.size());
  const double nominal = stabilityGrid(sc, loop, stabilitySpeedGrid()).worst_radius;
  EXPECT_EQ(all.worst_radius, std::max(nominal, *std::max_element(per_corner.begin(), per_corner.end())));
  // A corner is the plant alone: the same grid on a scenario whose plant valve, Kb and latency are set by hand.
  Scenario by_hand = sc;
  by_hand.setup.aircraft.brake.delay_s = corners[7].delay_s;
  by_hand.setup.aircraft.brake.lag_s = corners[7].lag_s;
  by_hand.setup.aircraft.brake.torque_gain_Nm_per_Pa *= corners[7].torque_gain_scale;
  by_hand.brakes.sensors.ideal = false;
  by_hand.brakes.sensors.latency_s = corners[7].sensor_latency_s;
  EXPECT_EQ(stabilityGrid(by_hand, loop, stabilitySpeedGrid()).worst_radius, per_corner[7]);
  // Reported, not hidden: the shipped torque gains are unstable at the 10 ms-delay corners (README, "Robust
  // stability"); the Monte Carlo's landings that ring into tens of deep skids on uniform runways are those.
  for (std::size_t i = 0; i < corners.size(); ++i)
    if (corners[i].delay_s == b.valve_delay_s.hi) EXPECT_GT(per_corner[i], 1.0) << i;
}

TEST(AdrcTorqueLinearisation, TheTunersStabilityTermCoversTheTorqueFormAndTheValveCorners) {
  const Scenario sc = test::with(test::landingOn("mixed"), test::controller(AdrcTorqueParams{}));
  TuningObjectiveSettings s;
  s.log_scale = true;
  s.stability_penalty = 10.0;
  s.stability_margin = 0.0;
  const AdrcTorqueParams g;
  const std::vector<double> position = {std::log10(g.k1), std::log10(g.k2), std::log10(g.beta01), std::log10(g.beta02)};
  const LoopLinearisation loop = [](const ControllerContext& ctx, const SlipLoopPoint& p) {
    return linearisedAdrcTorqueLoop(AdrcTorqueParams{}, ctx, p);
  };
  // The plant alone: stable (0.991), no term.
  EXPECT_NEAR(TuningObjective({sc}, s).stabilityRadius(position), stabilityGrid(sc, loop, stabilitySpeedGrid()).worst_radius,
              1e-9);
  EXPECT_EQ(TuningObjective({sc}, s).stabilityPenalty(position), 0.0);
  // Over the valve corners: unstable, the term's step and slope.
  s.stability_valve_corners = true;
  const double radius = stabilityOverValveCorners(sc, loop, stabilitySpeedGrid(), OperatingSlip::Peak).worst_radius;
  EXPECT_NEAR(TuningObjective({sc}, s).stabilityRadius(position), radius, 1e-9);
  EXPECT_NEAR(TuningObjective({sc}, s).stabilityPenalty(position), 10.0 * (1.0 + 100.0 * (radius - 1.0)), 1e-6);
}

TEST(AdrcTorqueLinearisation, AnObserverFasterThanTheSampleRateIsUnstableAsItsOwnEulerMatrixSays) {
  // correct() then predict() in fal's linear zone: (z1, z2) -> [[1 - h beta01, h], [-h beta02', 1]] (z1, z2) plus
  // the measurement and the input, beta02' = beta02 / delta^0.5. With h beta01 = 5 that matrix's radius is far above
  // 1 and it is the closed loop's dominant mode at every grid point.
  AdrcTorqueParams bad;
  bad.beta01 = 5000.0;
  const double h = 1e-3, b02 = bad.beta02 / std::sqrt(bad.delta);
  Eigen::Matrix2d E;
  E << 1.0 - h * bad.beta01, h, -h * b02, 1.0;
  const double observer = spectralRadius(E);
  EXPECT_GT(observer, 3.0);
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  const StabilityReport r = stabilityGrid(sc, bad, stabilitySpeedGrid());
  EXPECT_FALSE(r.stable());
  for (const StabilityPoint& pt : r.points) EXPECT_NEAR(pt.radius_relaxed, observer, 1e-3 * observer) << pt.speed_mps;
}

TEST(AdrcTorqueLinearisation, TheShippedDefaultsAreStableAtEveryGridPoint) {
  // Issue 10 item 5 for the torque form: controller/gains/adrc_torque.yaml (= AdrcTorqueParams{}) on the scenario's
  // plant, 72..4 m/s, dry, wet, ice, both tire laws, at lambda* and at slip_ref.
  const Scenario sc = test::with(test::landingOn("mixed"), test::adrc());
  for (OperatingSlip at : {OperatingSlip::Peak, OperatingSlip::Reference}) {
    const StabilityReport r = stabilityGrid(sc, AdrcTorqueParams{}, stabilitySpeedGrid(), at);
    EXPECT_TRUE(r.stable()) << r.worst_radius;
    EXPECT_EQ(r.points.size(), 3 * stabilitySpeedGrid().size());
  }
}

TEST(StabilityCommand, ReadsEitherAdrcFormAndRefusesAnotherControllerType) {
  const std::string dir = std::string(LGSIM_SOURCE_DIR);
  const test::CliOutcome torque = test::runLgsim("stability " + dir + "/controller/gains/adrc_torque.yaml --scenario " +
                                                 dir + "/scenarios/paper_mixed_runway.yaml");
  EXPECT_EQ(torque.exit_code, 0) << torque.output;
  EXPECT_NE(torque.output.find("linearised adrc_torque loop"), std::string::npos) << torque.output;
  EXPECT_NE(torque.output.find("verdict: stable at every point"), std::string::npos);
  // The transducer's set (feed (c), its own radius and taper): stable too, at the peak and at its tapered reference.
  for (const char* at : {"", " --at-slip-ref"}) {
    const test::CliOutcome transducer = test::runLgsim("stability " + dir + "/controller/gains/adrc_torque_transducer.yaml" +
                                                       at + " --scenario " + dir + "/scenarios/paper_mixed_runway.yaml");
    EXPECT_EQ(transducer.exit_code, 0) << transducer.output;
    EXPECT_NE(transducer.output.find("verdict: stable at every point"), std::string::npos) << at;
  }
  const test::CliOutcome paper = test::runLgsim("stability " + dir + "/controller/gains/adrc_default.yaml --scenario " +
                                                dir + "/scenarios/paper_mixed_runway.yaml");
  EXPECT_EQ(paper.exit_code, 3) << paper.output;  // TheShippedDefaultsAreUnstable... above
  const test::TempDir tmp;
  const std::string pid = (tmp.path() / "pid.yaml").string();
  std::ofstream(pid) << "type: pid\nkp_Pa: 1e6\n";
  const test::CliOutcome refused = test::runLgsim("stability " + pid + " --scenario " + dir +
                                                  "/scenarios/paper_mixed_runway.yaml");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(pid + ": key 'type'"), std::string::npos) << refused.output;
}

}  // namespace
}  // namespace lgsim
