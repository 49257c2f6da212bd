// The relaxation-length tire at low speed (docs/model.md, "Low-speed tire"): below v_b the friction is handed
// from the relaxed slip to the kinematic slip, so that a braked wheel released from a lock spins up to rolling
// and not past it. Closed forms of the blend, the released wheel over a grid of speeds down to v_off (with and
// without the blend, so that the test shows what it guards against), and closed-loop runs of the reduced model
// with the relaxation tire under every feedback controller, whose minimum slip the summary reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <cmath>
#include <numbers>
#include <utility>
#include <string>
#include <vector>

#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_spin_submodel.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/run/runner.hpp"
#include "support/setups.hpp"

namespace lgsim {
namespace {

TEST(LowSpeedTire, BlendWeightClosedForm) {
  const double vb = 12.0;
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(vb, vb), 1.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(70.0, vb), 1.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(0.5 * vb, vb), 0.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(0.0, vb), 0.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(0.75 * vb, vb), 0.5);       // the cubic's midpoint
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(-9.0, vb), relaxedSlipWeight(9.0, vb));  // even in v
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(3.0, 0.0), 1.0);             // v_b = 0: relaxed at every speed
  double previous = 0.0;
  for (double v = 0.0; v <= 1.2 * vb; v += 0.05) {
    const double w = relaxedSlipWeight(v, vb);
    EXPECT_GE(w, previous - 1e-15);
    previous = w;
  }
  // The force slip is the relaxed one at speed, the kinematic one at walking pace, a mix between.
  EXPECT_DOUBLE_EQ(relaxedForceSlip(0.4, 0.1, 30.0, vb), 0.4);
  EXPECT_DOUBLE_EQ(relaxedForceSlip(0.4, 0.1, 4.0, vb), 0.1);
  EXPECT_DOUBLE_EQ(relaxedForceSlip(0.4, 0.1, 9.0, vb), 0.25);
}

/// The dry runway and one main wheel's static share of the weight, b / (a + b) W / n (spec 1), without lift: the
/// heaviest low-speed load, and the load every wheel-spin check below rolls under.
struct MainWheelOnDry {
  PacejkaCoefficients dry;
  double rolling_radius_m = 0.0, Fz_N = 0.0;
  /// The wheel sub-model's inputs at hub speed v, unbraked, with the friction slope mu'(0) = B C D (spec 2).
  [[nodiscard]] WheelSubmodelInputs inputs(double v_mps) const {
    WheelSubmodelInputs in{v_mps, 0.0, Fz_N, 0.0, 0.0, 0.0, rolling_radius_m, 0.0};
    in.friction_slope = dry.B * dry.C * dry.D;
    return in;
  }
};
MainWheelOnDry mainWheelOnDry(const AircraftParams& ac) {
  MainWheelOnDry w;
  if (!findNamedCondition("dry", w.dry)) throw std::runtime_error("no dry runway");
  w.rolling_radius_m = ac.mainWheel().rolling_radius_m;
  w.Fz_N = (1.0 - ac.staticNoseShare()) * ac.weight_N() / ac.braked_wheels;
  return w;
}

/// Lowest kinematic slip of a main wheel released from a lock (omega = 0, relaxed slip 1, brake pressure
/// and command 0) at hub speed v, rolling on dry under the quasi-static load of one main wheel, over 0.4 s.
double lowestSlipAfterRelease(double v_mps, const RelaxedSlipLaw& law) {
  const AircraftParams ac = referenceAircraft();
  WheelSubmodelParams p;
  p.spin_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  p.bearing_damping_Nms = ac.mainWheel().bearing_damping_Nms;
  p.tire_law = law;
  p.brake = ac.brake;
  const MainWheelOnDry wheel = mainWheelOnDry(ac);
  const PacejkaCoefficients& dry = wheel.dry;
  const double R = wheel.rolling_radius_m;
  const WheelSubmodelInputs in = wheel.inputs(v_mps);
  WheelSubmodelState x{0.0, 1.0, 0.0};
  WheelSubmodelIntegrals acc;
  auto mu = [&dry](double slip, double) { return dry.mu(slip); };
  double lowest = 1.0;
  const double dt = 2e-5;
  for (int k = 0; k < 20000; ++k) {
    advanceWheelSubmodel(p, in, mu, x, acc, 0.0, dt, 1);
    lowest = std::min(lowest, kinematicSlip(v_mps, x.omega_radps, R));
  }
  return lowest;
}

/// The rim's largest lead over rolling that the carcass can pay for: a spring c_x = Fz mu'(0) / sigma loaded
/// to the peak force D Fz stores E = (D Fz)^2 / (2 c_x); spent on the wheel's spin, E = J (dv / R)^2 / 2.
double carcassOverSpinBound_mps() {
  const AircraftParams ac = referenceAircraft();
  const MainWheelOnDry wheel = mainWheelOnDry(ac);
  const PacejkaCoefficients& dry = wheel.dry;
  const double Fz = wheel.Fz_N;
  const double c_x = Fz * dry.B * dry.C * dry.D / ac.mainTire().relaxation_length_m;
  const double E = 0.5 * std::pow(dry.D * Fz, 2) / c_x;
  return ac.mainWheel().rolling_radius_m * std::sqrt(2.0 * E / ac.mainWheel().spin_inertia_kgm2);
}

/// The wheel-tire spin mode of a free main wheel rolling on dry at its static load at a held hub speed v: the
/// damped frequency and damping ratio of lambda(t) after a small slip disturbance (1e-4, where mu is linear),
/// from the successive extrema of the free response A exp(-zeta omega_n t) cos(omega_d t + phi).
struct SpinMode {
  double omega_n_radps = 0.0, zeta = 0.0;
};
SpinMode measuredSpinMode(double v_mps, double carcass_damping_time_s) {
  const AircraftParams ac = referenceAircraft();
  WheelSubmodelParams p;
  p.spin_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  p.bearing_damping_Nms = 0.0;
  p.braked = false;
  p.tire_law = ac.mainTire().relaxedSlipLaw();
  p.tire_law.carcass_damping_time_s = carcass_damping_time_s;
  const MainWheelOnDry wheel = mainWheelOnDry(ac);
  const PacejkaCoefficients& dry = wheel.dry;
  const double R = wheel.rolling_radius_m;
  const WheelSubmodelInputs in = wheel.inputs(v_mps);
  WheelSubmodelState x{v_mps / R * (1.0 - 1e-4), 0.0, 0.0};
  WheelSubmodelIntegrals acc;
  auto mu = [&dry](double slip, double) { return dry.mu(slip); };
  const double dt = 1e-6;
  std::vector<std::pair<double, double>> extrema;  // (t, |lambda|) at each sign change of lambda_dot
  double previous = kinematicSlip(v_mps, x.omega_radps, R), previous_rate = 0.0;
  for (int k = 1; k <= 100000 && extrema.size() < 5; ++k) {
    advanceWheelSubmodel(p, in, mu, x, acc, 0.0, dt, 1);
    const double lambda = kinematicSlip(v_mps, x.omega_radps, R);
    const double rate = lambda - previous;
    if (k > 1 && rate * previous_rate < 0.0) extrema.emplace_back(k * dt, std::abs(previous));
    previous = lambda;
    previous_rate = rate;
  }
  if (extrema.size() < 3) throw std::runtime_error("the mode does not oscillate");
  // Extrema are half a damped period apart; each halves the amplitude by exp(-zeta omega_n T_d / 2).
  const double half_period = (extrema[2].first - extrema[0].first) / 2.0;
  const double decrement = std::log(extrema[0].second / extrema[2].second) / 2.0;  // per half period
  const double omega_d = std::numbers::pi / half_period;
  const double zeta = decrement / std::hypot(std::numbers::pi, decrement);
  return {omega_d / std::sqrt(1.0 - zeta * zeta), zeta};
}

// The closed form docs/model.md 3.4 derives for the damping of (M3c), and from which the default tau_c is chosen:
// omega_n = omega_n0 / sqrt(1 + b tau_c), zeta = (b + omega_n0^2 tau_c) / (2 omega_n0 sqrt(1 + b tau_c)), b = v / sigma,
// omega_n0^2 = R^2 Fz mu'(0) / (J sigma), against the simulated wheel. tau_c = 0 is spec 2's (M3): zeta about
// v / 200 m/s; the default (5 ms) is checked by the formula at v_b and 72 m/s (it is too well damped to oscillate
// measurably), the formula itself at 0, 1 and 2 ms, where the mode still rings.
TEST(LowSpeedTire, CarcassDamperDampsTheWheelTireModeAsDerived) {
  const AircraftParams ac = referenceAircraft();
  const MainWheelOnDry wheel = mainWheelOnDry(ac);
  const PacejkaCoefficients& dry = wheel.dry;
  const double R = wheel.rolling_radius_m, J = ac.mainWheel().spin_inertia_kgm2;
  const double sigma = ac.mainTire().relaxation_length_m;
  const double Fz = wheel.Fz_N;
  const double omega_n0 = std::sqrt(R * R * Fz * dry.B * dry.C * dry.D / (J * sigma));
  auto predicted = [&](double v, double tau) {
    const double b = v / sigma;
    return SpinMode{omega_n0 / std::sqrt(1.0 + b * tau), (b + omega_n0 * omega_n0 * tau) / (2.0 * omega_n0 * std::sqrt(1.0 + b * tau))};
  };
  for (double v : {20.0, 40.0}) {
    for (double tau : {0.0, 0.001, 0.002}) {
      SCOPED_TRACE("v = " + std::to_string(v) + " m/s, tau_c = " + std::to_string(tau) + " s");
      const SpinMode m = measuredSpinMode(v, tau), f = predicted(v, tau);
      std::printf("v %4.1f m/s tau_c %.3f s: omega_n %.1f (closed form %.1f) rad/s, zeta %.4f (%.4f)\n", v, tau,
                  m.omega_n_radps, f.omega_n_radps, m.zeta, f.zeta);
      EXPECT_NEAR(m.omega_n_radps, f.omega_n_radps, 0.01 * f.omega_n_radps);
      EXPECT_NEAR(m.zeta, f.zeta, 0.02 * f.zeta);
    }
  }
  // The shipped tau_c: the lightly damped mode of (M3) (0.06 at v_b on dry) is damped at zeta near 0.9.
  const double tau = ac.mainTire().carcass_damping_time_s;
  EXPECT_LT(predicted(ac.mainTire().relaxation_blend_speed_mps, 0.0).zeta, 0.07);
  EXPECT_GT(predicted(ac.mainTire().relaxation_blend_speed_mps, tau).zeta, 0.9);
  EXPECT_GT(predicted(72.0, tau).zeta, 0.85);
}

// A released wheel runs ahead of rolling only on what its carcass can store, at every speed from 4 m/s (the lowest
// anti-skid off speed shipped) to 60 m/s, with the shipped law: the sliding tread (M3a), the blend (M3b) and the
// carcass damper (M3c). The rows before it show what each part guards against: (M3) as spec 2 writes it stores an
// unbounded deflection at a lock and throws the wheel far past rolling at any speed; the blend removes that below
// v_b / 2; the damper does not bound what a constant sigma stored (the former default, 3.5x the bound at 12 m/s).
TEST(LowSpeedTire, ReleasedWheelDoesNotOverSpinOverSpeedGrid) {
  const RelaxedSlipLaw shipped = referenceAircraft().mainTire().relaxedSlipLaw();  // M3a, M3b and M3c
  ASSERT_LT(shipped.sliding_share_min, 1.0);
  ASSERT_GT(shipped.blend_speed_mps, 0.0);
  ASSERT_GT(shipped.carcass_damping_time_s, 0.0);
  RelaxedSlipLaw plain = shipped;  // (M3) as spec 2 writes it
  plain.sliding_share_min = 1.0;
  plain.blend_speed_mps = 0.0;
  plain.carcass_damping_time_s = 0.0;
  RelaxedSlipLaw blend_only = plain;  // the first default
  blend_only.blend_speed_mps = shipped.blend_speed_mps;
  RelaxedSlipLaw constant_sigma = shipped;  // the former default: blend and damper, sigma constant
  constant_sigma.sliding_share_min = 1.0;
  for (double v : {4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 14.0, 17.0, 20.0, 25.0, 30.0, 40.0, 60.0}) {
    SCOPED_TRACE("v = " + std::to_string(v) + " m/s");
    const double lowest_shipped = lowestSlipAfterRelease(v, shipped);
    std::printf("v %5.1f m/s: lowest slip (M3) %.4f | M3b %.4f | M3b+M3c (former default) %.4f | M3a-c (default) %.4f"
                " | carcass bound %.4f\n",
                v, lowestSlipAfterRelease(v, plain), lowestSlipAfterRelease(v, blend_only),
                lowestSlipAfterRelease(v, constant_sigma), lowest_shipped, -carcassOverSpinBound_mps() / v);
    // Below v_b / 2 the friction follows the kinematic slip: no over-spin at all.
    if (v <= 0.5 * shipped.blend_speed_mps) EXPECT_GE(lowest_shipped, -1e-3);
    // Above, the rim runs ahead of rolling only on what the carcass stored.
    EXPECT_GE(lowest_shipped * v, -carcassOverSpinBound_mps());
  }
  // (M3) alone stores far more than a carcass can: three times the bound at 5 m/s; with a constant sigma the blend
  // and the damper still leave twice the bound at 12 m/s, where the blend has not yet begun.
  EXPECT_LT(lowestSlipAfterRelease(5.0, plain) * 5.0, -3.0 * carcassOverSpinBound_mps());
  EXPECT_LT(lowestSlipAfterRelease(12.0, constant_sigma) * 12.0, -2.0 * carcassOverSpinBound_mps());
}

// The closed loop at low speed: the reduced model with the relaxation tire (where the over-spin was found: slip
// down to -1.72 at 3.6 m/s) and its defaults (the sliding tread M3a, the blend M3b, the damper M3c), from 20 m/s down to 4 m/s under
// every feedback controller on each runway. Every run completes (its invariants hold, scenarios/run/invariants.hpp)
// and its lowest slip (`slip_min`) stays within what the carcass can store.
TEST(LowSpeedTire, ClosedLoopRunsWithTheShippedRelaxationTireStayNearRollingDownToTheOffSpeed) {
  const std::vector<std::pair<std::string, ControllerConfig>> controllers = {
      {"pid", test::controller(PidParams{})},         {"bang_bang", test::controller(BangBangParams{})},
      {"adrc", test::adrc()},                         {"ladrc", test::controller(LadrcParams{})},
      {"pbm", test::controller(PbmParams{})}};
  const double blend_speed_mps = referenceAircraft().mainTire().relaxation_blend_speed_mps;
  for (const std::string runway : {"dry", "wet", "ice"}) {
    for (const auto& [name, config] : controllers) {
      SCOPED_TRACE(name + " on " + runway);
      Scenario sc = test::with(test::landingOn(runway), config);
      sc.setup.reduced.tire_relaxation = true;
      sc.setup.initial.speed_mps = 20.0;
      sc.setup.end.speed_mps = 4.0;
      sc.brakes.anti_skid.off_speed_mps = 4.0;
      try {
        const RunResult r = runScenario(sc);
        std::printf("%s on %s: slip_min %.4f\n", name.c_str(), runway.c_str(), r.metrics.slip_min);
        // Below v_b / 2 the wheel cannot over-spin at all; above, only on the carcass's stored energy.
        EXPECT_GE(r.metrics.slip_min, -carcassOverSpinBound_mps() / (0.5 * blend_speed_mps));
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
}

// The residual class of the random scenarios (README "Reliability"): on the reduced model with the relaxation tire,
// a controller drove (M3)'s lightly damped wheel-tire mode (zeta 0.06 at 12 m/s on dry) into a limit cycle in which
// the relaxed slip dipped below 0, the friction drove the wheel, and with the main gear 0.4 m behind a CG 2 m high
// Eqs. 2-3 put the nose load below 0 (bang-bang on dry from 25 m/s: at 0.06 s). With the carcass damper of the
// default (M3c) the same run brakes to 12 m/s with both gear loads >= 0 at every controller sample and the rim never
// leading rolling by more than the carcass can pay for (carcassOverSpinBound_mps, 4.5 m/s; measured 2.6 m/s).
TEST(LowSpeedTire, TheCarcassDamperEndsTheLimitCycleThatDroveTheNoseLoadNegative) {
  auto reproducer = [](double carcass_damping_time_s, double sliding_share_min) {
    Scenario sc = test::with(test::landingOn("dry"), test::controller(BangBangParams{}));
    sc.setup.reduced.tire_relaxation = true;
    sc.setup.aircraft.geometry.main_gear_aft_m = 0.4;
    sc.setup.aircraft.geometry.cg_height_m = 2.0;
    sc.setup.aircraft.gear.main.tire.carcass_damping_time_s = carcass_damping_time_s;
    sc.setup.aircraft.gear.main.tire.sliding_relaxation_share_min = sliding_share_min;
    sc.setup.initial.speed_mps = 25.0;
    sc.setup.end.speed_mps = 12.0;
    return sc;
  };
  const double shipped = referenceAircraft().mainTire().carcass_damping_time_s;
  ASSERT_GT(shipped, 0.0);
  const RunResult r = runScenarioKeepingSamples(reproducer(shipped, referenceAircraft().mainTire().sliding_relaxation_share_min));
  ASSERT_TRUE(r.metrics.stopped);
  ASSERT_FALSE(r.record.control.empty());
  double lead_max_mps = 0.0;
  for (const ControlSample& c : r.record.control) {
    ASSERT_GE(c.Fz_nose_N, 0.0) << "t = " << c.t_s;
    ASSERT_GE(c.Fz_main_N, 0.0) << "t = " << c.t_s;
    lead_max_mps = std::max(lead_max_mps, -c.slip * std::max(c.v_mps, kSlipSpeedFloor_mps));
  }
  std::printf("tau_c %.3f s: slip_min %.4f, largest lead of the rim over rolling %.3f m/s (carcass bound %.3f m/s)\n",
              shipped, r.metrics.slip_min, lead_max_mps, carcassOverSpinBound_mps());
  EXPECT_LE(lead_max_mps, carcassOverSpinBound_mps());
  EXPECT_GE(r.metrics.slip_min, -carcassOverSpinBound_mps() / 12.0);
  // Spec 2's (M3) with the blend: the run's own check ends it on the negative nose load; so it does with the sliding
  // tread (M3a) but no damper, since M3a bounds the deflection at large slip, not the mode's damping about rolling.
  for (double sliding_share_min : {1.0, 0.1}) {
    SCOPED_TRACE("sliding share min " + std::to_string(sliding_share_min));
    try {
      (void)runScenario(reproducer(0.0, sliding_share_min));
      ADD_FAILURE() << "(M3) without the damper was expected to drive the nose load negative";
    } catch (const SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find("nose-gear load"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace lgsim
