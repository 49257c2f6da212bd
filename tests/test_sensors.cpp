// The anti-skid's measurement models (issue 4 item 5): ideal by default, the nose-wheel reference speed,
// quantisation, seeded noise, latency; the slip from the sensors, not the model, unless ideal.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/sensors.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

PlantTruth truthAt(double t, double v, double omega) {
  PlantTruth s;
  s.t_s = t;
  s.speed_mps = v;
  s.wheel_omega_radps = omega;
  s.rolling_radius_m = 0.34;  // differs from the nominal 0.35 on purpose
  s.slip = 0.123;             // the tire element's own slip: only ideal sensors may report it
  s.nose_wheel_radius_m = 0.30;
  s.nose_wheel_omega_radps = v / 0.30;
  return s;
}

TEST(Sensors, IdealReportsTheModelsOwnSlip) {
  SensorModel m;
  const WheelSensors w = m.measure(truthAt(0.0, 50.0, 120.0), 0.35);
  EXPECT_EQ(w.slip, 0.123);
  EXPECT_EQ(w.ground_speed_mps, 50.0);
}

TEST(Sensors, NonIdealSlipComesFromTheMeasuredSpeedsAndTheNominalRadius) {
  SensorSettings s;
  s.ideal = false;
  s.ground_speed = GroundSpeedSource::NoseWheel;
  SensorModel m(s);
  const WheelSensors w = m.measure(truthAt(0.0, 50.0, 120.0), 0.35);
  EXPECT_NEAR(w.ground_speed_mps, 50.0, 1e-12);  // the free nose wheel: omega r_nose
  EXPECT_NEAR(w.slip, (50.0 - 120.0 * 0.35) / 50.0, 1e-12);
}

TEST(Sensors, QuantisesTheWheelSpeed) {
  SensorSettings s;
  s.ideal = false;
  s.wheel_speed_quantum_radps = 0.5;
  SensorModel m(s);
  EXPECT_DOUBLE_EQ(m.measure(truthAt(0.0, 50.0, 120.2), 0.35).wheel_omega_radps, 120.0);
  EXPECT_DOUBLE_EQ(m.measure(truthAt(0.001, 50.0, 120.3), 0.35).wheel_omega_radps, 120.5);
}

TEST(Sensors, NoiseIsReproducibleFromItsSeedAndHasItsStandardDeviation) {
  SensorSettings s;
  s.ideal = false;
  s.wheel_speed_noise_radps = 2.0;
  s.seed = 42;
  SensorModel a(s), b(s);
  double sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double wa = a.measure(truthAt(k * 1e-3, 50.0, 120.0), 0.35).wheel_omega_radps;
    EXPECT_EQ(wa, b.measure(truthAt(k * 1e-3, 50.0, 120.0), 0.35).wheel_omega_radps);
    sum2 += (wa - 120.0) * (wa - 120.0);
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 2.0, 0.05);
  a.reset();
  SensorModel c(s);
  EXPECT_EQ(a.measure(truthAt(0.0, 50.0, 120.0), 0.35).wheel_omega_radps,
            c.measure(truthAt(0.0, 50.0, 120.0), 0.35).wheel_omega_radps);
}

TEST(Sensors, LatencyDelaysTheReading) {
  SensorSettings s;
  s.ideal = false;
  s.latency_s = 0.003;
  SensorModel m(s);
  for (int k = 0; k <= 10; ++k) {
    const WheelSensors w = m.measure(truthAt(k * 1e-3, 50.0, 100.0 + k), 0.35);
    EXPECT_DOUBLE_EQ(w.wheel_omega_radps, 100.0 + std::max(k - 3, 0)) << k;
  }
}

TEST(Sensors, ScenarioSectionIsStrict) {
  // A scenario file of the test's own (the loader's checks are the subject), on the reference aircraft.
  const test::TempDir dir("lgsim_sensors");
  const std::string file =
      dir.write("dry.yaml", test::scenarioYaml("dry", "runway: {segments: [{from_m: 0, condition: dry}]}\n"));
  EXPECT_NO_THROW((void)loadScenarioFile(file, {"sensors.ideal=false", "sensors.latency_s=0.01"}));
  EXPECT_THROW((void)loadScenarioFile(file, {"sensors.latency_s=0.01"}), InputError);  // ideal admits no other key
  EXPECT_THROW((void)loadScenarioFile(file, {"sensors.ideal=false", "sensors.latency_s=-1"}), InputError);
  const Scenario sc = loadScenarioFile(file, {"sensors.ideal=false", "sensors.ground_speed=nose_wheel"});
  EXPECT_FALSE(sc.brakes.sensors.ideal);
  EXPECT_EQ(sc.brakes.sensors.ground_speed, GroundSpeedSource::NoseWheel);
}

TEST(Sensors, NoseWheelReferenceRunsTheAdrc) {
  Scenario sc = test::with(test::landingOn("dry"), test::adrc());
  sc.brakes.sensors.ideal = false;
  sc.brakes.sensors.ground_speed = GroundSpeedSource::NoseWheel;
  const RunResult r = runScenario(sc);
  EXPECT_TRUE(r.metrics.stopped);
  EXPECT_FALSE(r.metrics.wheel_locked);
}

}  // namespace
}  // namespace lgsim
