// The metrics of spec section 8 on synthetic records whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

// The mixed runway by distance (dry, wet from 300 m, ice from 450 m), oracle at 1 kHz, v_off = 7 m/s.
Scenario mixed() { return test::landingOn("mixed"); }

// A record at 1 kHz, speed falling 72 -> 8 m/s in 20 s, position from the speed, slip from `slip(t)`.
template <class SlipOfTime>
RunRecord syntheticRecord(SlipOfTime slip) {
  RunRecord rec;
  double x = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * 1e-3;
    const double v = 72.0 - 3.2 * t;
    ControlSample c;
    c.t_s = t;
    c.x_m = x;
    c.wheel_x_m = x;
    c.v_mps = v;
    c.slip = slip(t, x);
    c.Fz_main_N = 50e3;
    c.Fz_nose_N = 30e3;
    c.braking = true;
    rec.control.push_back(c);
    x += v * 1e-3;
  }
  rec.end_reason = EndReason::EndSpeed;
  rec.t_end_s = 20.0;
  rec.x_end_m = x;
  rec.v_end_mps = 8.0;
  return rec;
}

TEST(Metrics, SlipBandDeepSkidsLockAndItaeOnASyntheticRecord) {
  const Scenario sc = mixed();
  // Slip 0.10 except: 0.5 at [2, 2.2) s (a 200 ms deep skid), 0.5 at [3, 3.04) s (40 ms: too short to
  // count), 0.97 at [4, 4.01) s (a lock sample run), 0.2 at [6, 7) s (out of band, not deep).
  auto slip = [](double t, double) {
    if (t >= 2.0 && t < 2.2) return 0.5;
    if (t >= 3.0 && t < 3.04) return 0.5;
    if (t >= 4.0 && t < 4.01) return 0.97;
    if (t >= 6.0 && t < 7.0) return 0.2;
    return 0.10;
  };
  const RunMetrics m = computeMetrics(sc, syntheticRecord(slip));
  EXPECT_EQ(m.deep_skid_count, 1);
  EXPECT_NEAR(m.deep_skid_longest_s, 0.2, 1.5e-3);
  EXPECT_TRUE(m.wheel_locked);
  // Out of band: 200 + 40 + 10 + 1000 samples of 20001.
  EXPECT_NEAR(m.slip_in_band_fraction, 1.0 - 1250.0 / 20001.0, 1e-4);
  // ITAE = sum t |0.1 - slip| h: closed form of each piece, integral of t over [a, b) = (b^2 - a^2) / 2.
  auto piece = [](double a, double b, double e) { return e * (b * b - a * a) / 2.0; };
  const double itae = piece(2.0, 2.2, 0.4) + piece(3.0, 3.04, 0.4) + piece(4.0, 4.01, 0.87) + piece(6.0, 7.0, 0.1);
  EXPECT_NEAR(m.itae, itae, 2e-3 * itae);
}

TEST(Metrics, SwitchRecoveryIsTheTimeUntilTheSlipStaysInTheBand) {
  const Scenario sc = mixed();  // dry -> wet at 300 m, wet -> ice at 450 m
  // After each switch: out of band for 150 ms, back in for 50 ms (too short to count), out for 30 ms,
  // then in band for good: recovery = 0.23 s.
  double x_wet = -1.0, t_wet = -1.0, t_ice = -1.0;
  auto slip = [&](double t, double x) {
    if (x >= 300.0 && t_wet < 0.0) t_wet = t;
    if (x >= 450.0 && t_ice < 0.0) t_ice = t;
    for (double ts : {t_wet, t_ice}) {
      if (ts < 0.0) continue;
      const double dt = t - ts;
      if (dt < 0.15) return 0.3;
      if (dt >= 0.15 && dt < 0.20) return 0.1;
      if (dt >= 0.20 && dt < 0.23) return 0.2;
    }
    (void)x_wet;
    return 0.1;
  };
  const RunRecord rec = syntheticRecord(slip);
  const std::vector<double> rec_times = switchRecoveryTimes(sc, rec);
  ASSERT_EQ(rec_times.size(), 2u);
  EXPECT_NEAR(rec_times[0], 0.23, 1.5e-3);
  EXPECT_NEAR(rec_times[1], 0.23, 1.5e-3);
  const RunMetrics m = computeMetrics(sc, rec);
  ASSERT_TRUE(m.switch_recovery_max_s.has_value());
  EXPECT_NEAR(*m.switch_recovery_max_s, 0.23, 1.5e-3);
}

TEST(Metrics, ADeepSkidIsLongerThan50msCountedInSamplesWhereverItStarts) {
  // Spec 8: "longer than 50 ms". At h = 1 ms, 50 samples above 0.3 are not a deep skid, 51 are, for any
  // start sample (sample times k * 1e-3 do not round the same way everywhere).
  const Scenario sc = mixed();
  for (int start : {1000, 1234, 4567, 9999}) {
    for (int length : {50, 51}) {
      auto slip = [&](double t, double) {
        const long k = std::lround(t * 1e3);
        return (k >= start && k < start + length) ? 0.5 : 0.1;
      };
      const RunMetrics m = computeMetrics(sc, syntheticRecord(slip));
      EXPECT_EQ(m.deep_skid_count, length > 50 ? 1 : 0) << "start " << start << " length " << length;
    }
  }
}

TEST(Metrics, StopIsMeasuredAtTheAntiSkidOffSpeedWhenTheRunGoesOnBelowIt) {
  // v(t) = 72 - 3.2 t reaches v_off = 7 m/s at t = 65 / 3.2 = 20.3125 s; x there = 72 t - 1.6 t^2.
  Scenario sc = mixed();
  sc.setup.end.speed_mps = 4.0;
  RunRecord rec;
  double x = 0.0;
  for (int k = 0; k <= 21500; ++k) {
    const double t = k * 1e-3, v = 72.0 - 3.2 * t;
    ControlSample c;
    c.t_s = t;
    c.x_m = c.wheel_x_m = 72.0 * t - 1.6 * t * t;
    c.v_mps = v;
    c.slip = 0.1;
    c.braking = v > 7.0;
    rec.control.push_back(c);
    x = c.x_m;
  }
  rec.end_reason = EndReason::EndSpeed;
  rec.t_end_s = 21.5;
  rec.x_end_m = x;
  rec.v_end_mps = 72.0 - 3.2 * 21.5;
  const RunMetrics m = computeMetrics(sc, rec);
  const double t_off = 65.0 / 3.2;
  EXPECT_NEAR(m.stop_time_s, t_off, 1e-6);
  EXPECT_NEAR(m.stop_distance_m, 72.0 * t_off - 1.6 * t_off * t_off, 1e-3);
}

TEST(Metrics, NoSwitchNoRecovery) {
  const Scenario dry = test::landingOn("dry");
  const RunMetrics m = computeMetrics(dry, syntheticRecord([](double, double) { return 0.1; }));
  EXPECT_FALSE(m.switch_recovery_max_s.has_value());
  EXPECT_DOUBLE_EQ(m.slip_in_band_fraction, 1.0);
  EXPECT_EQ(m.deep_skid_count, 0);
  EXPECT_FALSE(m.wheel_locked);
}

}  // namespace
}  // namespace lgsim
