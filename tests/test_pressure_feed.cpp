// The ESO fed the measured brake pressure (spec 11, option (c) of spec 10's "What the ESO is fed"): the pressure
// transducer model (lag, noise, quantisation, its own seeded stream) and the ADRC closed loop with it.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/sensors.hpp"
#include "controller/valve_model.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

PlantTruth pressureAt(double t, double P) {
  PlantTruth s;
  s.t_s = t;
  s.speed_mps = 50.0;
  s.wheel_omega_radps = 130.0;
  s.rolling_radius_m = 0.35;
  s.brake_pressure_Pa = P;
  return s;
}

SensorSettings transducer(double lag_s, double noise_Pa, double quantum_Pa) {
  SensorSettings s;
  s.pressure_lag_s = lag_s;
  s.pressure_noise_Pa = noise_Pa;
  s.pressure_quantum_Pa = quantum_Pa;
  return s;
}

TEST(PressureTransducer, FollowsARampWithItsFirstOrderLag) {
  // A ramp P = R t from rest: the lag's exact response is Pm(t) = R (t - tau (1 - exp(-t / tau))), which the
  // transducer's first-order-hold solution reproduces at every reading, then a constant: Pm -> P.
  const double R = 400e6, tau = 0.002;
  SensorModel m(transducer(tau, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(m.measure(pressureAt(0.0, 0.0), 0.35).brake_pressure_Pa, 0.0);
  for (int k = 1; k <= 12; ++k) {
    const double t = k * 1e-3;
    const double Pm = m.measure(pressureAt(t, R * t), 0.35).brake_pressure_Pa;
    EXPECT_NEAR(Pm, R * (t - tau * (1.0 - std::exp(-t / tau))), 1e-3) << k;
  }
  double Pm = 0.0;
  for (int k = 13; k <= 60; ++k) Pm = m.measure(pressureAt(k * 1e-3, R * 0.012), 0.35).brake_pressure_Pa;
  EXPECT_NEAR(Pm, R * 0.012, 1e-3 * R * 0.012);
}

TEST(PressureTransducer, QuantisesAndAddsSeededNoiseOfItsSigmaWithoutTouchingTheWheelSpeedNoise) {
  SensorSettings s = transducer(0.0, 0.05e6, 0.01e6);
  s.ideal = false;
  s.wheel_speed_noise_radps = 0.2;
  s.seed = 7;
  SensorModel a(s), b(s);
  SensorSettings quiet = s;
  quiet.pressure_noise_Pa = 0.0;
  SensorModel c(quiet);
  double sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const WheelSensors wa = a.measure(pressureAt(k * 1e-3, 4e6), 0.35);
    const WheelSensors wb = b.measure(pressureAt(k * 1e-3, 4e6), 0.35);
    const WheelSensors wc = c.measure(pressureAt(k * 1e-3, 4e6), 0.35);
    EXPECT_EQ(wa.brake_pressure_Pa, wb.brake_pressure_Pa);
    EXPECT_EQ(wa.wheel_omega_radps, wc.wheel_omega_radps);  // the wheel-speed stream is the transducer-free one
    const double q = wa.brake_pressure_Pa / 0.01e6;
    EXPECT_NEAR(q, std::round(q), 1e-6);
    sum2 += (wa.brake_pressure_Pa - 4e6) * (wa.brake_pressure_Pa - 4e6);
  }
  // sigma^2 + quantum^2 / 12 (uniform rounding error): 0.05 MPa and 0.0029 MPa.
  EXPECT_NEAR(std::sqrt(sum2 / n), std::hypot(0.05e6, 0.01e6 / std::sqrt(12.0)), 0.002e6);
}

TEST(PressureFeed, MeasuredRateIsTheTorqueRateOfTwoReadings) {
  BrakeActuatorParams valve = referenceAircraft().brake;
  TorqueRateOutput out(valve, EsoFeed::MeasuredPressure);
  out.reset(0.0);
  out.primeMeasuredPressure(0.2e6);  // below P0: no torque
  EXPECT_DOUBLE_EQ(out.measuredRate(2.3e6, 1e-3), valve.torque_gain_Nm_per_Pa * (2.3e6 - valve.return_pressure_Pa) / 1e-3);
  EXPECT_DOUBLE_EQ(out.measuredRate(1.3e6, 1e-3), valve.torque_gain_Nm_per_Pa * (1.3e6 - 2.3e6) / 1e-3);
}

Scenario adrcOnDry(EsoFeed feed, const SensorSettings& sensors) {
  ControllerConfig c = test::adrc();
  std::get<AdrcParams>(c.params).eso_feed = feed;
  Scenario sc = test::with(test::landingOn("dry"), c);
  sc.brakes.sensors = sensors;
  return sc;
}

TEST(PressureFeed, APerfectTransducerOnTheNominalPlantFeedsWhatTheExactValveCopyPredicts) {
  // On the nominal plant, feed (b)'s valve copy predicts the torque rate of the coming sample, and feed (c)
  // measures the same interval's rate one sample later, which is when (b)'s prediction is used. With a perfect
  // transducer (no lag, noise or quantum) the two observers see the same input, so the runs agree up to the copy's
  // own integration error.
  const SensorSettings perfect = transducer(0.0, 0.0, 0.0);
  const RunResult b = runScenario(adrcOnDry(EsoFeed::ValveModel, perfect));
  const RunResult c = runScenario(adrcOnDry(EsoFeed::MeasuredPressure, perfect));
  ASSERT_TRUE(b.metrics.stopped && c.metrics.stopped);
  EXPECT_NEAR(c.metrics.stop_distance_m, b.metrics.stop_distance_m, 1e-3 * b.metrics.stop_distance_m);
  EXPECT_NEAR(c.metrics.peak_slip, b.metrics.peak_slip, 0.01);
  EXPECT_NEAR(c.metrics.slip_in_band_fraction, b.metrics.slip_in_band_fraction, 0.01);
}

TEST(PressureFeed, TheDefaultTransducerBrakesOnDryWithoutLockOrDeepSkid) {
  const RunResult r = runScenario(adrcOnDry(EsoFeed::MeasuredPressure, SensorSettings{}));
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_FALSE(r.metrics.wheel_locked);
  EXPECT_EQ(r.metrics.deep_skid_count, 0);
  EXPECT_GT(*r.metrics.braking_efficiency, 0.9);
}

TEST(PressureFeed, TheKeysAreReadAndChecked) {
  const test::TempDir dir("lgsim_pressure_feed");
  const std::string file =
      dir.write("dry.yaml", test::scenarioYaml("dry", "runway: {segments: [{from_m: 0, condition: dry}]}\n"));
  const Scenario sc = loadScenarioFile(file, {"controller.type=adrc", "controller.eso_feed=measured_pressure",
                                              "sensors.pressure_lag_s=0.004", "sensors.pressure_noise_MPa=0.1",
                                              "sensors.pressure_quantum_MPa=0.02"});
  EXPECT_EQ(std::get<AdrcParams>(sc.brakes.controller.params).eso_feed, EsoFeed::MeasuredPressure);
  EXPECT_DOUBLE_EQ(sc.brakes.sensors.pressure_lag_s, 0.004);
  EXPECT_DOUBLE_EQ(sc.brakes.sensors.pressure_noise_Pa, 0.1e6);
  EXPECT_DOUBLE_EQ(sc.brakes.sensors.pressure_quantum_Pa, 0.02e6);
  EXPECT_THROW((void)loadScenarioFile(file, {"sensors.pressure_noise_MPa=-1"}), InputError);
  EXPECT_THROW((void)loadScenarioFile(file, {"controller.type=adrc", "controller.eso_feed=pressure"}), InputError);
}

}  // namespace
}  // namespace lgsim
