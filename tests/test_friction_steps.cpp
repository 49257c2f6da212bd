// The causal bound at a high-to-low friction step (spec 11, "What no causal controller can avoid";
// gear_dynamics/release_bound.hpp) against the spec's published figures, and the avoidable / unavoidable
// classification of a run's deep skids and locks (scenarios/run/friction_steps.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "gear_dynamics/release_bound.hpp"
#include "models/ground_loads.hpp"
#include "scenarios/run/friction_steps.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

PacejkaCoefficients named(const char* c) {
  PacejkaCoefficients p;
  findNamedCondition(c, p);
  return p;
}

/// A valve of spec 4 with another delay, lag and rate limit.
BrakeActuatorParams valve(double delay_s, double lag_s, double rate_MPa_per_s) {
  BrakeActuatorParams v = referenceAircraft().brake;
  v.delay_s = delay_s;
  v.lag_s = lag_s;
  v.rate_limit_Pa_per_s = rate_MPa_per_s * 1e6;
  return v;
}

/// Spec 11's set-up: the main wheel held at slip 0.10 on dry at speed v with load Fz (0: the quasi-static load
/// braking at mu(0.10), chute out), the valve settled on the pressure that holds it, then the step to wet.
/// Spec 11's figures are for spec 2's tire, (M3) with a constant sigma and without the carcass damper (tau_c = 0);
/// `carcass_damping_time_s` < 0 keeps that, otherwise the tire is the shipped one (the sliding tread M3a on) with the
/// given tau_c (the default's figures: CarcassDamperPassesTheDropSoonerSoTheBoundPeaksNoLower).
ReleaseBoundInput heldOnDry(double v, double Fz, const BrakeActuatorParams& plant_valve, bool relaxation,
                            double carcass_damping_time_s = -1.0) {
  const AircraftParams ac = referenceAircraft();
  const PacejkaCoefficients dry = named("dry");
  const double slip = 0.10, mu = dry.mu(slip), r = ac.mainWheel().rolling_radius_m;
  const AirframeForces f = airframeForces(ac, v, true);
  const double load = Fz > 0.0 ? Fz : quasiStaticGearLoads(ac, f, mu).main_per_wheel_N;
  const double a = longitudinalAcceleration(ac, f, mu, load);
  ReleaseBoundInput in;
  in.wheel.spin_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  in.wheel.bearing_damping_Nms = ac.mainWheel().bearing_damping_Nms;
  in.wheel.tire_law = ac.mainTire().relaxedSlipLaw();
  in.wheel.tire_law.carcass_damping_time_s = std::max(carcass_damping_time_s, 0.0);
  if (carcass_damping_time_s < 0.0) in.wheel.tire_law.sliding_share_min = 1.0;
  in.wheel.relaxation = relaxation;
  in.wheel.brake = plant_valve;
  in.tire = named("wet");
  in.speed_mps = v;
  in.accel_mps2 = a;
  in.omega_radps = v * (1.0 - slip) / r;
  in.kappa = slip;
  in.radius_m = r;
  in.load_N = load;
  // Constant slip: omega_dot = a (1 - slip) / r, so J omega_dot = mu Fz r - Bw omega - Tb gives the torque.
  const double Tb = mu * load * r - in.wheel.bearing_damping_Nms * in.omega_radps -
                    in.wheel.spin_inertia_kgm2 * a * (1.0 - slip) / r;
  in.pressure_Pa = plant_valve.return_pressure_Pa + Tb / plant_valve.torque_gain_Nm_per_Pa;
  in.command_at_valve_Pa = in.pressure_Pa;  // settled: every command in the delay line is this one
  return in;
}

ReleaseBoundResult bound(const ReleaseBoundInput& in) { return releaseBound(in, kDeepSkidSlip, kLockedSlip); }

const BrakeActuatorParams kNominal = referenceAircraft().brake;

// Spec 11 quotes the load only at 14 m/s (Fz 50-60 kN); its other figures are bracketed here by the bound at
// 50 kN and at 60 kN (the quasi-static load braking on dry is 47-49 kN at 25-38 m/s, lighter than either).
TEST(ReleaseBound, At38MetresPerSecondTheNominalValveKeepsTheSlipUnderTheDeepSkidLine) {
  // Spec 11: "At 38 m/s (the distance layout's dry-to-wet switch): peak 0.29, never above 0.3" (spec 4 gives
  // "under 0.27" for the same release): the peak within [0.25, 0.30], no time above 0.3, at 50 kN and below.
  for (double Fz : {0.0, 50e3}) {
  const ReleaseBoundResult b = bound(heldOnDry(38.0, Fz, kNominal, true));
  EXPECT_GT(b.peak_slip, 0.25);
  EXPECT_LE(b.peak_slip, 0.30);
  EXPECT_EQ(b.time_above_deep_s, 0.0);
  EXPECT_EQ(b.lock_s, 0.0);
  }
}

TEST(ReleaseBound, At25MetresPerSecondADeepSkidOfAboutThirtyMillisecondsCannotBeAvoided) {
  // Spec 11: "At 25 m/s: peak 0.43, 33 ms above 0.3": between the bound at 50 kN and at 60 kN.
  const ReleaseBoundResult light = bound(heldOnDry(25.0, 50e3, kNominal, true));
  const ReleaseBoundResult heavy = bound(heldOnDry(25.0, 60e3, kNominal, true));
  EXPECT_LE(light.peak_slip, 0.43);
  EXPECT_GE(heavy.peak_slip, 0.43);
  EXPECT_LE(light.time_above_deep_s, 0.033);
  EXPECT_GE(heavy.time_above_deep_s, 0.033);
}

TEST(ReleaseBound, At14MetresPerSecondTheSlipReachesLockAtTheHigherLoad) {
  // Spec 11: "At 14 m/s, Fz 50-60 kN: peak 0.70-1.0, 55-86 ms above 0.3, and a lock of up to about 20 ms at
  // the higher load". The ends of those ranges belong to the ends of the load range; each within the range
  // widened by 10 ms, the load ordering strict.
  const ReleaseBoundResult light = bound(heldOnDry(14.0, 50e3, kNominal, true));
  const ReleaseBoundResult heavy = bound(heldOnDry(14.0, 60e3, kNominal, true));
  for (const ReleaseBoundResult& b : {light, heavy}) {
    EXPECT_GE(b.peak_slip, 0.65);
    EXPECT_LE(b.peak_slip, 1.0 + 1e-9);
    EXPECT_GE(b.time_above_deep_s, 0.045);
    EXPECT_LE(b.time_above_deep_s, 0.096);
    EXPECT_LE(b.lock_s, 0.030);
  }
  EXPECT_GT(heavy.peak_slip, light.peak_slip);
  EXPECT_GT(heavy.time_above_deep_s, light.time_above_deep_s);
  EXPECT_GE(heavy.peak_slip, kLockedSlip);
  EXPECT_GT(heavy.lock_s, 0.0);
}

// The shipped tire's carcass damper (M3c, 5 ms) passes a share tau_c v / (sigma + tau_c v) of a slip step to the
// force at once (0.22 at 14 m/s, 0.43 at 38 m/s), so the wheel feels the drop sooner: the bound's peak slip is at
// least (M3)'s at each of the spec's points (printed for docs/model.md 12.2; the most at 14 m/s and 50 kN, 0.80
// against 0.71).
TEST(ReleaseBound, TheCarcassDamperPassesTheDropSoonerSoTheBoundPeaksNoLower) {
  const double tau_c = referenceAircraft().mainTire().carcass_damping_time_s;
  ASSERT_GT(tau_c, 0.0);
  for (const auto& [v, Fz] : std::vector<std::pair<double, double>>{{38.0, 50e3}, {25.0, 50e3}, {25.0, 60e3},
                                                                  {14.0, 50e3}, {14.0, 60e3}}) {
    const ReleaseBoundResult plain = bound(heldOnDry(v, Fz, kNominal, true));
    const ReleaseBoundResult damped = bound(heldOnDry(v, Fz, kNominal, true, tau_c));
    std::printf("v %4.1f m/s Fz %2.0f kN: (M3) peak %.3f, %2.0f ms above 0.3, lock %2.0f ms | tau_c %.3f s: peak %.3f, "
                "%2.0f ms, lock %2.0f ms\n", v, Fz / 1e3, plain.peak_slip, plain.time_above_deep_s * 1e3,
                plain.lock_s * 1e3, tau_c, damped.peak_slip, damped.time_above_deep_s * 1e3, damped.lock_s * 1e3);
    EXPECT_GE(damped.peak_slip, plain.peak_slip - 1e-9);
  }
}

TEST(ReleaseBound, InstantaneousSlipLocksLongerThanTheRelaxedTire) {
  // Spec 11: "With instantaneous slip (no relaxation) it is worse (14 m/s: lock 33 ms)".
  const ReleaseBoundResult relaxed = bound(heldOnDry(14.0, 60e3, kNominal, true));
  const ReleaseBoundResult instant = bound(heldOnDry(14.0, 60e3, kNominal, false));
  EXPECT_GT(instant.lock_s, relaxed.lock_s);
  EXPECT_NEAR(instant.lock_s, 0.033, 0.012);
}

TEST(ReleaseBound, TheSlowCornersOfTheRobustnessSetMakeADeepSkidAt38MetresPerSecondUnavoidable) {
  // Spec 11: delay 10 ms and rate 250 MPa/s (lag 15 ms): 64 ms above 0.3 at 38 m/s; lag 30 ms (delay 5 ms):
  // 76 ms; all three slow: 125 ms. Each between the bound at 50 kN and at 60 kN, above the 50 ms of a deep skid.
  struct Corner {
    BrakeActuatorParams valve;
    double spec_s;
  };
  for (const Corner& c : {Corner{valve(0.010, 0.015, 250.0), 0.064}, Corner{valve(0.005, 0.030, 400.0), 0.076},
                          Corner{valve(0.010, 0.030, 250.0), 0.125}}) {
    const ReleaseBoundResult light = bound(heldOnDry(38.0, 50e3, c.valve, true));
    const ReleaseBoundResult heavy = bound(heldOnDry(38.0, 60e3, c.valve, true));
    EXPECT_LE(light.time_above_deep_s, c.spec_s) << c.spec_s;
    EXPECT_GE(heavy.time_above_deep_s, c.spec_s) << c.spec_s;
    EXPECT_GT(light.time_above_deep_s, kDeepSkidMinDuration_s) << c.spec_s;
  }
  const ReleaseBoundResult delay_rate = bound(heldOnDry(38.0, 50e3, valve(0.010, 0.015, 250.0), true));
  const ReleaseBoundResult lag = bound(heldOnDry(38.0, 50e3, valve(0.005, 0.030, 400.0), true));
  const ReleaseBoundResult all = bound(heldOnDry(38.0, 50e3, valve(0.010, 0.030, 250.0), true));
  EXPECT_LT(delay_rate.time_above_deep_s, lag.time_above_deep_s);
  EXPECT_LT(lag.time_above_deep_s, all.time_above_deep_s);
}

TEST(ReleaseBound, CommandsStillInTheDelayLineArriveAfterTheStep) {
  // The same wheel, but the last 4 ms of commands before the step asked for the full 10 MPa: they reach the
  // valve after the step and the wheel must skid deeper than with the settled command.
  ReleaseBoundInput in = heldOnDry(38.0, 0.0, kNominal, true);
  const ReleaseBoundResult settled = bound(in);
  for (int k = 1; k <= 4; ++k) in.pending.emplace_back(k * 1e-3, 10e6);
  EXPECT_GT(bound(in).peak_slip, settled.peak_slip + 0.02);
}

TEST(ReleaseBound, EachMillisecondTheControllerNeedsToNoticeTheStepAddsToTheSkid) {
  // The bound for a controller that keeps its settled command for a reaction time d after the step, then releases:
  // with d = 0 it is the causal bound itself; the later the release, the deeper and longer the excursion.
  ReleaseBoundInput in = heldOnDry(38.0, 50e3, kNominal, true);
  const ReleaseBoundResult at_once = bound(in);
  in.held_command_Pa = in.command_at_valve_Pa;

  // What is held is the command given: a controller that had already released before the step (held 0) does no
  // worse than the bound; one that had asked for the full 10 MPa does worse than one holding the settled command.
  {
    ReleaseBoundInput released = in, full = in;
    released.reaction_s = full.reaction_s = 0.005;
    released.held_command_Pa = 0.0;
    full.held_command_Pa = 10e6;
    in.reaction_s = 0.005;
    EXPECT_LE(bound(released).peak_slip, at_once.peak_slip + 1e-12);
    EXPECT_GT(bound(full).peak_slip, bound(in).peak_slip + 0.02);
    in.reaction_s = 0.0;
  }

  // Closed-form lower bound on the peak: the settled torque Tb acts until the release reaches the valve (its delay
  // after the reaction), while the wet tire gives at most D_wet Fz r, so J omega_dot <= D_wet Fz r - Tb (the
  // bearing's damping only adds to the deceleration): at T = delay + d, omega <= omega0 - (Tb - D_wet Fz r) T / J,
  // and the slip 1 - omega r / v(T) is at least that of this omega.
  const PacejkaCoefficients wet = named("wet");
  const double Tb = (in.pressure_Pa - kNominal.return_pressure_Pa) * kNominal.torque_gain_Nm_per_Pa;
  const double surplus = Tb - wet.D * in.load_N * in.radius_m;
  ASSERT_GT(surplus, 0.0);  // dry's torque at slip 0.10 is beyond what wet can hold: the wheel must slow
  ReleaseBoundResult previous = at_once;
  for (double d : {0.002, 0.005, 0.010, 0.020}) {
    in.reaction_s = d;
    const ReleaseBoundResult b = bound(in);
    const double T = kNominal.delay_s + d;
    const double omega_max = in.omega_radps - surplus * T / in.wheel.spin_inertia_kgm2;
    const double slip_min = 1.0 - omega_max * in.radius_m / (in.speed_mps + in.accel_mps2 * T);
    std::printf("reaction %4.0f ms: peak %.3f (closed-form floor %.3f), %5.1f ms above 0.3, lock %4.1f ms\n", d * 1e3,
                b.peak_slip, slip_min, b.time_above_deep_s * 1e3, b.lock_s * 1e3);
    EXPECT_GE(b.peak_slip, slip_min);
    EXPECT_GT(b.peak_slip, previous.peak_slip);
    EXPECT_GE(b.time_above_deep_s, previous.time_above_deep_s);
    previous = b;
  }
  // Spec 11's "never above 0.3" at 38 m/s holds only for a release at the step: 20 ms late it is a deep skid.
  EXPECT_EQ(at_once.time_above_deep_s, 0.0);
  EXPECT_GT(previous.time_above_deep_s, kDeepSkidMinDuration_s);
}

// A synthetic record of the dry-to-wet step on the mixed runway at 38 m/s: the wheel held at slip 0.10 (its
// state as heldOnDry) up to the step at t = 0.5 s (the wheel at 300 m), then a deep skid of 100 ms starting
// 20 ms after the step, and a lock of 5 ms inside it.
RunRecord stepRecord(const ReleaseBoundInput& held) {
  RunRecord rec;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 1e-3;
    ControlSample c;
    c.t_s = t;
    c.hub_speed_mps = c.v_mps = held.speed_mps + held.accel_mps2 * (t - 0.5);
    c.wheel_x_m = c.x_m = 300.0 + held.speed_mps * (t - 0.5);
    c.braking = true;
    c.Fz_main_N = held.load_N;
    c.Fz_nose_N = 30e3;
    c.wheel_omega_radps = c.hub_speed_mps * 0.9 / held.radius_m;
    c.rolling_radius_m = held.radius_m;
    c.force_slip = 0.10;
    c.brake_pressure_Pa = held.pressure_Pa;
    c.command_Pa = held.pressure_Pa;
    c.slip = 0.10;
    if (t >= 0.52 - 1e-9 && t < 0.62 - 1e-9) c.slip = 0.5;
    if (t >= 0.55 - 1e-9 && t < 0.555 - 1e-9) c.slip = 0.97;
    c.mu = 0.5;
    rec.control.push_back(c);
  }
  rec.end_reason = EndReason::EndSpeed;
  rec.t_end_s = 1.0;
  return rec;
}

TEST(FrictionSteps, TheSameSkidIsAvoidableWithTheNominalValveAndUnavoidableWithTheSlowOne) {
  Scenario sc = test::landingOn("mixed");
  sc.setup.reduced.tire_relaxation = true;
  const RunRecord rec = stepRecord(heldOnDry(38.0, 0.0, kNominal, true));

  const RunMetrics nominal = computeMetrics(sc, rec);
  ASSERT_EQ(nominal.friction_steps.steps.size(), 1u);
  const FrictionStep& s = nominal.friction_steps.steps[0];
  EXPECT_EQ(s.from, "dry");
  EXPECT_EQ(s.to, "wet");
  EXPECT_NEAR(s.t_s, 0.5, 1.5e-3);
  EXPECT_NEAR(s.v_mps, 38.0, 0.1);
  EXPECT_LE(s.bound_peak_slip, 0.30);
  EXPECT_NEAR(s.run_time_above_0p3_s, 0.100, 1.5e-3);
  EXPECT_NEAR(s.run_lock_s, 0.005, 1.5e-3);
  EXPECT_DOUBLE_EQ(s.run_peak_slip, 0.97);
  EXPECT_EQ(nominal.deep_skid_count, 1);
  EXPECT_EQ(nominal.friction_steps.deep_skids_avoidable, 1);
  EXPECT_EQ(nominal.friction_steps.deep_skids_unavoidable, 0);
  EXPECT_EQ(nominal.friction_steps.wheel_locks_avoidable, 1);
  EXPECT_NEAR(nominal.wheel_lock_longest_s, 0.005, 1.5e-3);

  // The plant's valve at the slow corner of spec 11 (the record is the same: the bound is the plant's).
  sc.setup.aircraft.brake = valve(0.010, 0.030, 250.0);
  const RunMetrics slow = computeMetrics(sc, stepRecord(heldOnDry(38.0, 0.0, sc.setup.aircraft.brake, true)));
  ASSERT_EQ(slow.friction_steps.steps.size(), 1u);
  EXPECT_GT(slow.friction_steps.steps[0].bound_time_above_0p3_s, kDeepSkidMinDuration_s);
  EXPECT_EQ(slow.friction_steps.deep_skids_unavoidable, 1);
  EXPECT_EQ(slow.friction_steps.deep_skids_avoidable, 0);
}

TEST(FrictionSteps, ASkidFarFromAnyStepIsAvoidable) {
  // The same record shifted: the skid starts 0.4 s after the step (outside the window).
  Scenario sc = test::landingOn("mixed");
  sc.setup.reduced.tire_relaxation = true;
  sc.setup.aircraft.brake = valve(0.010, 0.030, 250.0);
  RunRecord rec = stepRecord(heldOnDry(38.0, 0.0, sc.setup.aircraft.brake, true));
  for (ControlSample& c : rec.control) {
    c.slip = 0.10;
    if (c.t_s >= 0.9 - 1e-9 && c.t_s < 0.99 - 1e-9) c.slip = 0.5;
  }
  const RunMetrics m = computeMetrics(sc, rec);
  EXPECT_EQ(m.deep_skid_count, 1);
  EXPECT_EQ(m.friction_steps.deep_skids_avoidable, 1);
  EXPECT_EQ(m.friction_steps.deep_skids_unavoidable, 0);
}

TEST(FrictionSteps, OnTheTimeLayoutTheTireLawDecidesWhoseTheSwitchSkidIs) {
  // Reduced model, the paper's time layout with the ADRC: one dry-to-wet step at 10 s near 14 m/s. With the
  // relaxation tire at a constant sigma (the sliding tread off) the bound stays under 50 ms above 0.3 (39 ms: the
  // quasi-static load on the mains jumps about 12 % at the step, as the braking load transfer drops with mu, and
  // spins the released wheel up sooner), so every deep skid there is the controller's. The shipped tire's sliding
  // tread (M3a) shortens sigma at the held slip (0.46 sigma at 0.1 on dry), so the wheel feels the drop sooner and
  // the bound exceeds 50 ms, as it does with instantaneous slip (spec 11: "worse", and reaches lock): the first deep
  // skid after the step is the physics'. Every skid and lock is counted once either way.
  enum class TireLaw { ConstantSigma, Shipped, Instantaneous };
  for (TireLaw law : {TireLaw::ConstantSigma, TireLaw::Shipped, TireLaw::Instantaneous}) {
    SCOPED_TRACE(int(law));
    Scenario sc = test::with(test::landing(test::mixedRunwayByTime()), test::adrc());
    sc.setup.reduced.tire_relaxation = law != TireLaw::Instantaneous;
    if (law == TireLaw::ConstantSigma) sc.setup.aircraft.gear.main.tire.sliding_relaxation_share_min = 1.0;
    const RunResult r = runScenario(sc);
    const FrictionStepReport& f = r.metrics.friction_steps;
    ASSERT_EQ(f.steps.size(), 1u);
    EXPECT_NEAR(f.steps[0].t_s, 10.0, 1.5e-3);
    EXPECT_EQ(f.steps[0].from, "dry");
    EXPECT_EQ(f.steps[0].to, "wet");
    EXPECT_NEAR(f.steps[0].v_mps, 14.3, 1.0);
    EXPECT_EQ(f.deep_skids_avoidable + f.deep_skids_unavoidable, r.metrics.deep_skid_count);
    EXPECT_EQ(f.wheel_locks_avoidable + f.wheel_locks_unavoidable > 0, r.metrics.wheel_locked);
    std::printf("tire law %d: bound %.0f ms above 0.3, peak %.3f; deep skids %d (unavoidable %d)\n", int(law),
                f.steps[0].bound_time_above_0p3_s * 1e3, f.steps[0].bound_peak_slip, r.metrics.deep_skid_count,
                f.deep_skids_unavoidable);
    if (law == TireLaw::ConstantSigma) {
      EXPECT_LT(f.steps[0].bound_time_above_0p3_s, kDeepSkidMinDuration_s);
      EXPECT_EQ(f.deep_skids_unavoidable, 0);
      EXPECT_EQ(f.wheel_locks_unavoidable, 0);
    } else {
      EXPECT_GT(f.steps[0].bound_time_above_0p3_s, kDeepSkidMinDuration_s);
      if (law == TireLaw::Instantaneous) EXPECT_GE(f.steps[0].bound_peak_slip, kLockedSlip);
      ASSERT_GE(r.metrics.deep_skid_count, 1);
      EXPECT_EQ(f.deep_skids_unavoidable, 1);  // one step excuses at most one skid
      EXPECT_LE(f.wheel_locks_unavoidable, 1);
    }
    // The summary carries them under the documented names.
    ASSERT_TRUE(r.summary["friction_steps"].is_array());
    EXPECT_DOUBLE_EQ(r.summary["friction_steps"][0]["bound_time_above_0p3_s"].get<double>(),
                     f.steps[0].bound_time_above_0p3_s);
    EXPECT_EQ(r.summary["deep_skids_unavoidable"].get<int>(), f.deep_skids_unavoidable);
  }
}

TEST(FrictionEfficiency, IsTheMeanRatioOfFrictionUsedToThePeak) {
  // Synthetic: mu = 0.5 on dry (D 0.8) before the step, 0.5 on wet (D 0.4, over 1) after: (500 * 0.625 + 501 *
  // 1.25) / 1001 over the 1001 braking samples.
  Scenario sc = test::landingOn("mixed");
  const RunMetrics m = computeMetrics(sc, stepRecord(heldOnDry(38.0, 0.0, kNominal, true)));
  ASSERT_TRUE(m.friction_efficiency.has_value());
  EXPECT_NEAR(*m.friction_efficiency, (500 * 0.625 + 501 * 1.25) / 1001.0, 1e-12);
}

TEST(FrictionEfficiency, TheOracleUsesNearlyThePeakAndTheLockedWheelFarLess) {
  // The oracle holds lambda*: mu near D. A locked wheel on wet uses mu(1) = 0.085 of D = 0.4 (spec 2 table).
  const RunResult oracle = runScenario(test::landingOn("wet"));
  ASSERT_TRUE(oracle.metrics.friction_efficiency.has_value());
  EXPECT_GT(*oracle.metrics.friction_efficiency, 0.97);
  EXPECT_LE(*oracle.metrics.friction_efficiency, 1.0 + 1e-9);
  const RunResult locked = runScenario(test::with(test::landingOn("wet"), test::controller(PilotPressureParams{})));
  EXPECT_LT(*locked.metrics.friction_efficiency, 0.35);
}

}  // namespace
}  // namespace lgsim
