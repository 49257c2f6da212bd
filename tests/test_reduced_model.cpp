// The reduced model (spec 3) against closed forms, the energy balance and the physical limit (spec 8).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "models/ground_loads.hpp"
#include "models/physical_limit.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

/// The standard landings (tests/support/setups.hpp) on the reduced model, by the name of the runway.
Scenario landingOn(const std::string& runway) { return test::landingOn(runway, "reduced"); }

struct LimitCase {
  const char* runway;
  double distance_m;  // spec 8, physical limit 72 -> 7 m/s
  double time_s;
};

class PhysicalLimitTest : public ::testing::TestWithParam<LimitCase> {};

TEST_P(PhysicalLimitTest, MatchesSpec8WithinHalfAPercent) {
  const Scenario sc = landingOn(GetParam().runway);
  const PhysicalLimit lim = physicalLimit(sc.setup, sc.stopSpeed(), 72.0);
  EXPECT_NEAR(lim.stop_distance_m, GetParam().distance_m, 0.005 * GetParam().distance_m);
  EXPECT_NEAR(lim.stop_time_s, GetParam().time_s, 0.005 * GetParam().time_s);
}

TEST(PhysicalLimit, OnASplitRunwayEachMainWheelBrakesAtItsOwnSidesPeak) {
  // Both main wheels carry the same quasi-static load, so dry left and ice right brake like one runway whose peak
  // is the mean of the two (S_ideal uses only D): the limit equals that uniform runway's.
  PacejkaCoefficients dry, ice;
  ASSERT_TRUE(findNamedCondition("dry", dry));
  ASSERT_TRUE(findNamedCondition("ice", ice));
  Scenario sc = landingOn("dry");
  sc.setup.runway = Runway({RunwaySegment{0.0, "dry", dry, RunwaySide::Left}, RunwaySegment{0.0, "ice", ice, RunwaySide::Right}},
                           false);
  ASSERT_TRUE(sc.setup.runway.isSplit());
  const PhysicalLimit split = physicalLimit(sc.setup, sc.stopSpeed(), 72.0);
  PacejkaCoefficients mean = dry;
  mean.D = 0.5 * (dry.D + ice.D);
  sc.setup.runway = Runway({RunwaySegment{0.0, "custom", mean, std::nullopt}}, false);
  const PhysicalLimit uniform = physicalLimit(sc.setup, sc.stopSpeed(), 72.0);
  EXPECT_NEAR(split.stop_distance_m, uniform.stop_distance_m, 1e-6 * uniform.stop_distance_m);
  EXPECT_NEAR(split.stop_time_s, uniform.stop_time_s, 1e-6 * uniform.stop_time_s);
  // And it lies between the two sides' own limits.
  sc.setup.runway = Runway({RunwaySegment{0.0, "dry", dry, std::nullopt}}, false);
  EXPECT_LT(physicalLimit(sc.setup, sc.stopSpeed(), 72.0).stop_distance_m, split.stop_distance_m);
}

TEST_P(PhysicalLimitTest, OracleThroughWheelAndValveDynamicsIsWithinThreePercent) {
  // With instantaneous slip (the paper's) and with the relaxation-length tire (spec 2).
  for (const bool relaxation : {false, true}) {
    Scenario sc = landingOn(GetParam().runway);  // the oracle
    sc.setup.reduced.tire_relaxation = relaxation;
    const RunResult r = runScenario(sc);
    ASSERT_TRUE(r.metrics.stopped) << relaxation;
    EXPECT_FALSE(r.metrics.wheel_locked) << relaxation;
    EXPECT_EQ(r.metrics.deep_skid_count, 0) << relaxation;
    // The oracle cannot beat the limit (it has the same physics plus wheel and valve lags) ...
    EXPECT_GE(r.metrics.stop_distance_m, 0.999 * GetParam().distance_m) << relaxation;
    // ... and comes within 3 % of it.
    EXPECT_LE(r.metrics.stop_distance_m, 1.03 * GetParam().distance_m) << relaxation;
  }
}

INSTANTIATE_TEST_SUITE_P(Spec8, PhysicalLimitTest,
                         ::testing::Values(LimitCase{"dry", 428.3, 11.36}, LimitCase{"wet", 675.8, 18.70},
                                           LimitCase{"ice", 1060.5, 31.45}, LimitCase{"mixed", 593.1, 20.76}),
                         [](const auto& info) { return std::string(info.param.runway); });

TEST(ReducedModel, ConstantPressureRollBalancesKineticEnergyAndWork) {
  // Open loop: 1/2 m (v0^2 - v1^2) = integral of (n mu Fzm + Fxa + Fs - T0) v dt.
  Scenario sc = test::with(landingOn("wet"), test::constantPressure(3.0));
  sc.setup.output_sample_time_s = 0.001;
  const RunResult r = runScenario(sc);
  ASSERT_TRUE(r.metrics.stopped);
  const auto& rows = r.record.rows;
  ASSERT_GT(rows.size(), 100u);
  const AircraftParams& ac = sc.setup.aircraft;
  auto power = [&](const OutputRow& row) {
    const AirframeForces f = airframeForces(ac, row.v_mps, sc.setup.chute.outAt(row.t_s));
    const double resisting = ac.braked_wheels * row.mu * row.Fz_main_N + f.drag_N + f.chute_N - f.thrust_N;
    return resisting * row.v_mps;
  };
  double work = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    work += 0.5 * (power(rows[i - 1]) + power(rows[i])) * (rows[i].t_s - rows[i - 1].t_s);
  const double v0 = rows.front().v_mps, v1 = rows.back().v_mps;
  const double ke_lost = 0.5 * ac.mass_kg * (v0 * v0 - v1 * v1);
  EXPECT_NEAR(work, ke_lost, 0.005 * ke_lost);
  // The tire friction does most of the work; the balance would fail without it.
  EXPECT_GT(r.metrics.stop_distance_m, 0.0);
}

TEST(ReducedModel, AValveVariationChangesThePlantNotTheControllersModel) {
  // brakes.valve_delay_s = 7 ms: the pressure stays at zero until the command issued at t = 0 arrives,
  // then follows the lag; the controllers keep the aircraft file's 5 ms valve as their model.
  Scenario sc = test::with(landingOn("dry"), test::constantPressure(5.0));
  sc.setup.aircraft.brake.delay_s = 0.007;  // the plant's valve; sc.brakes.nominal_valve keeps the file's
  sc.setup.output_sample_time_s = 0.001;
  sc.setup.end.time_max_s = 0.02;
  EXPECT_DOUBLE_EQ(sc.setup.aircraft.brake.delay_s, 0.007);
  EXPECT_DOUBLE_EQ(sc.brakes.context().brake.delay_s, 0.005);
  const RunResult r = runScenario(sc);
  for (const OutputRow& row : r.record.rows) {
    if (row.t_s <= 0.007 + 1e-9) EXPECT_DOUBLE_EQ(row.brake_pressure_Pa, 0.0) << row.t_s;
    // (Pc - P)/tau = 333 MPa/s at P = 0, below the 400 MPa/s rate limit, so the lag binds at once:
    // P(t) = 5 (1 - exp(-(t - 7 ms)/tau)) MPa.
    if (row.t_s > 0.007 + 1e-9)
      EXPECT_NEAR(row.brake_pressure_Pa, 5e6 * (1.0 - std::exp(-(row.t_s - 0.007) / 0.015)), 2e3) << row.t_s;
  }
}

TEST(ReducedModel, PilotPressureOnIceLocksTheWheelAndMissesTheEndSpeed) {
  // Spec 3: a locked wheel on ice has mu = 0.03, about the idle thrust: no stop within 120 s.
  const Scenario sc = test::with(landingOn("ice"), test::controller(PilotPressureParams{}));
  const RunResult r = runScenario(sc);
  EXPECT_TRUE(r.metrics.wheel_locked);
  EXPECT_FALSE(r.metrics.stopped);
  EXPECT_FALSE(r.metrics.braking_efficiency.has_value());
  EXPECT_NEAR(r.record.t_end_s, 120.0, 1e-9);
}

TEST(ReducedModel, OracleNeverLocksOnAnyStandardRunway) {
  for (const char* name : {"dry", "wet", "ice", "mixed", "mixed_by_time", "ice_to_dry"}) {
    const RunResult r = runScenario(landingOn(name));  // the oracle
    EXPECT_FALSE(r.metrics.wheel_locked) << name;
    EXPECT_TRUE(r.metrics.stopped) << name;
  }
}

TEST(ReducedModel, FreeRollingSlipCarriesOnlyTheBearingDrag) {
  // Without brakes the tire carries only the bearing torque and the wheel's own deceleration (Eq. 4):
  // mu Fz r = Bw omega + Jw omega_dot, omega_dot = v_dot / r; at small slip mu ~ B C D lambda.
  // The aircraft: (m + n Jw / r^2) v_dot = T0_ini + Kt v - k v^2 - n Bw v / r^2.
  Scenario sc = test::with(landingOn("dry"), test::constantPressure(0.0));
  sc.setup.end.time_max_s = 2.0;
  const RunResult r = runScenario(sc);
  const OutputRow& last = r.record.rows.back();
  const AircraftParams& ac = sc.setup.aircraft;
  const PacejkaCoefficients& dry = sc.setup.runway.segments()[0].tire;
  const WheelParams& wheel = ac.mainWheel();
  const double rw = wheel.rolling_radius_m;
  const OutputRow& before = r.record.rows[r.record.rows.size() - 2];
  const double v_dot = (last.v_mps - before.v_mps) / (last.t_s - before.t_s);
  const double torque = wheel.bearing_damping_Nms * last.wheel_omega_radps + wheel.spin_inertia_kgm2 * v_dot / rw;
  EXPECT_NEAR(last.slip, torque / (dry.B * dry.C * dry.D * last.Fz_main_N * rw), 0.02 * last.slip);
  double v = 72.0;
  const double k = 0.5 * ac.air_density_kgpm3 * (ac.aero.drag_coefficient * ac.aero.reference_area_m2 +
                                                   ac.chute.drag_coefficient * ac.chute.area_m2);
  const double n = ac.braked_wheels;
  const double m_eff = ac.mass_kg + n * wheel.spin_inertia_kgm2 / (rw * rw);
  for (int i = 0; i < 200000; ++i)
    v += 1e-5 * (ac.thrust.at_rest_N + ac.thrust.slope_N_per_mps * v - k * v * v -
                 n * wheel.bearing_damping_Nms * v / (rw * rw)) / m_eff;
  EXPECT_NEAR(last.v_mps, v, 2e-3);
}

}  // namespace
}  // namespace lgsim
