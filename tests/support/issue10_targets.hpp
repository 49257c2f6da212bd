// Issue 10's nominal targets as test checks, shared by the tests of the controllers that are held to them.
#pragma once

#include <gtest/gtest.h>

#include "controller/basic_controllers.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/setups.hpp"

namespace lgsim::test {

/// The run's braking efficiency over the oracle's on the same scenario and model (the multibody model's own limit).
inline double oracleEfficiencyRatio(const Scenario& sc, const RunResult& r) {
  Scenario oracle = sc;
  oracle.brakes.controller = controller(OracleParams{});
  const RunResult o = runScenario(oracle);
  EXPECT_TRUE(r.metrics.braking_efficiency.has_value() && o.metrics.braking_efficiency.has_value());
  if (!r.metrics.braking_efficiency || !o.metrics.braking_efficiency) return 0.0;
  return *r.metrics.braking_efficiency / *o.metrics.braking_efficiency;
}

/// paper_mixed_runway_time (its 10 s switch at 14 m/s, where spec 11's causal bound allows one deep skid and a brief
/// lock): at most one deep skid, no longer than 120 ms; any lock under 60 ms; slip in band >= 0.8; efficiency >= 0.99
/// of the oracle's.
inline void expectTimeLayoutTargets(const Scenario& sc) {
  const RunResult r = runScenario(sc);
  ASSERT_TRUE(r.metrics.stopped);
  EXPECT_LE(r.metrics.deep_skid_count, 1);
  EXPECT_LT(r.metrics.deep_skid_longest_s, 0.120);
  EXPECT_LT(r.metrics.wheel_lock_longest_s, 0.060);
  EXPECT_GE(r.metrics.slip_in_band_fraction, 0.8);
  EXPECT_GE(oracleEfficiencyRatio(sc, r), 0.99);
}

}  // namespace lgsim::test
