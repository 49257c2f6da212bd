// The robustness set as a sampler and `lgsim robustness` (issue 10, spec 11): every drawn value lies in spec 11's
// bounds, the layouts come in equal shares, a sample depends on (seed, index) only (not on the sample count, nor
// on the thread count of the run), the sweep's --robustness draws the same plants, each row's `lgsim run`
// command reproduces the row, the table's percentiles are the csv's, and the tuning parts (the robustness term,
// the baselines' tuned vectors, controller files) do what they say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "controller/adrc_torque.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/robustness.hpp"
#include "scenarios/run/robustness_set.hpp"
#include "scenarios/run/sweep.hpp"
#include "scenarios/run/tunable_controller.hpp"
#include "scenarios/run/tuning_objective.hpp"
#include "tests/support/files.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;
using test::runLgsim;

const std::string kScenarios = std::string(LGSIM_SOURCE_DIR) + "/scenarios/";

bool within(double x, const RobustnessRange& r) { return x >= r.lo && x <= r.hi; }

TEST(RobustnessSet, EveryDrawLiesInSpec11sBoundsAndTheLayoutsComeInEqualShares) {
  const RobustnessSetBounds& b = robustnessSetBounds();
  // Spec 11's numbers, restated here so that a changed bound fails this test.
  EXPECT_EQ(b.valve_delay_s.lo, 0.003);
  EXPECT_EQ(b.valve_delay_s.hi, 0.010);
  EXPECT_EQ(b.valve_lag_s.lo, 0.010);
  EXPECT_EQ(b.valve_lag_s.hi, 0.030);
  EXPECT_EQ(b.valve_rate_limit_MPa_per_s.lo, 250.0);
  EXPECT_EQ(b.valve_rate_limit_MPa_per_s.hi, 500.0);
  EXPECT_EQ(b.torque_gain_scale.lo, 0.8);
  EXPECT_EQ(b.torque_gain_scale.hi, 1.2);
  EXPECT_EQ(b.sensor_latency_s.hi, 0.002);
  EXPECT_EQ(b.aircraft_mass_kg.lo, 12000.0);
  EXPECT_EQ(b.aircraft_mass_kg.hi, 15000.0);
  EXPECT_EQ(b.cg_height_offset_m.lo, -0.1);
  EXPECT_EQ(b.cg_height_offset_m.hi, 0.1);
  EXPECT_EQ(b.D_scale.lo, 0.85);
  EXPECT_EQ(b.D_scale.hi, 1.15);
  EXPECT_EQ(b.initial_speed_mps.lo, 62.0);
  EXPECT_EQ(b.initial_speed_mps.hi, 82.0);

  const std::size_t n = 2000;
  std::map<std::string, std::size_t> layouts;
  double delay_min = 1.0, delay_max = 0.0, speed_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const RobustnessDraw d = drawRobustness(11, i);
    EXPECT_TRUE(within(d.valve_delay_s, b.valve_delay_s)) << i;
    EXPECT_TRUE(within(d.valve_lag_s, b.valve_lag_s)) << i;
    EXPECT_TRUE(within(d.valve_rate_limit_MPa_per_s, b.valve_rate_limit_MPa_per_s)) << i;
    EXPECT_TRUE(within(d.torque_gain_scale, b.torque_gain_scale)) << i;
    EXPECT_TRUE(within(d.sensor_latency_s, b.sensor_latency_s)) << i;
    EXPECT_TRUE(within(d.aircraft_mass_kg, b.aircraft_mass_kg)) << i;
    EXPECT_TRUE(within(d.cg_height_offset_m, b.cg_height_offset_m)) << i;
    EXPECT_TRUE(within(d.initial_speed_mps, b.initial_speed_mps)) << i;
    EXPECT_LT(d.sensor_seed, 2147483648ul);
    EXPECT_EQ(d.layout, robustnessLayoutNames()[i % 4]) << i;
    EXPECT_EQ(d.D_scale.size(), d.layout == "mixed" ? 3u : 1u) << i;
    for (double s : d.D_scale) EXPECT_TRUE(within(s, b.D_scale)) << i;
    ++layouts[d.layout];
    delay_min = std::min(delay_min, d.valve_delay_s);
    delay_max = std::max(delay_max, d.valve_delay_s);
    speed_sum += d.initial_speed_mps;
  }
  for (const auto& name : robustnessLayoutNames()) EXPECT_EQ(layouts[name], n / 4) << name;
  // Uniform, not stuck at a corner: the draws span the interval and the mean is its midpoint (sd of the mean of
  // 2000 uniform draws on a 20 m/s interval: 20 / sqrt(12 * 2000) = 0.13 m/s; 5 sd allowed).
  EXPECT_LT(delay_min, 0.003 + 0.007 * 0.01);
  EXPECT_GT(delay_max, 0.010 - 0.007 * 0.01);
  EXPECT_NEAR(speed_sum / n, 72.0, 5 * 20.0 / std::sqrt(12.0 * n));
}

TEST(RobustnessSet, ASampleDependsOnTheSeedAndItsIndexOnly) {
  const auto few = drawRobustnessSamples(5, 10), many = drawRobustnessSamples(5, 60);
  for (std::size_t i = 0; i < few.size(); ++i) {
    EXPECT_EQ(few[i].overrides, many[i].overrides) << i;
    EXPECT_EQ(few[i].values, many[i].values) << i;
  }
  const auto other = drawRobustnessSamples(6, 10);
  for (std::size_t i = 0; i < few.size(); ++i) EXPECT_NE(few[i].overrides, other[i].overrides) << i;
  // lgsim sweep --robustness draws the same plants (one sampler for both commands).
  SweepSettings s;
  s.robustness = true;
  s.samples = 10;
  s.seed = 5;
  const SweepPlan plan = drawSweepPlan(s);
  for (std::size_t i = 0; i < few.size(); ++i) EXPECT_EQ(plan.samples[i].overrides, few[i].overrides) << i;
}

TEST(RobustnessSet, TheOverridesLoadAsExactlyTheDrawnPlant) {
  for (std::size_t i = 0; i < 4; ++i) {
    const RobustnessDraw d = drawRobustness(3, i);
    const Scenario sc = loadScenarioFile(kScenarios + "paper_mixed_runway.yaml", robustnessOverrides(d));
    EXPECT_EQ(sc.setup.aircraft.brake.delay_s, d.valve_delay_s);
    EXPECT_EQ(sc.setup.aircraft.brake.lag_s, d.valve_lag_s);
    EXPECT_EQ(sc.setup.initial.speed_mps, d.initial_speed_mps);
    EXPECT_EQ(sc.setup.runway.segments().size(), d.D_scale.size());
  }
}

// --- the statistics ---

/// Hyndman-Fan type 7, written out again.
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (v.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(h);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - lo) * (v[hi] - v[lo]);
}

/// A csv line into fields (double quotes as robustness.csv writes them).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') out.back() += '"', ++k;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p) {
  std::istringstream in(test::readText(p));
  std::string line;
  std::getline(in, line);
  const auto header = csvFields(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto f = csvFields(line);
    EXPECT_EQ(f.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < f.size(); ++k) row[header[k]] = f[k];
    rows.push_back(row);
  }
  return rows;
}

TEST(RobustnessCommand, SameRowsOnOneAndTwoThreadsTheTableIsTheCsvsAndARowsCommandReproducesIt) {
  test::TempDir dir("robustness");
  const std::string pid_file = dir.write("pid_guess.yaml", "type: pid\nkp_Pa: 2.0e7\nki_Pa_per_s: 4.0e8\nkd_Pa_s: 2.0e4\n");
  const std::string common = "robustness " + kScenarios + "paper_mixed_runway.yaml --controller-file " + pid_file +
                             " --samples 8 --seed 4 --protection both --model reduced";
  const auto one = runLgsim(common + " --threads 1 --out " + (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = runLgsim(common + " --threads 2 --out " + (dir / "two").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_EQ(test::readText(dir / "one/robustness.csv"), test::readText(dir / "two/robustness.csv"));

  const auto rows = readCsv(dir / "two/robustness.csv");
  ASSERT_EQ(rows.size(), 16u);
  const nlohmann::json j = nlohmann::json::parse(test::readText(dir / "two/robustness.json"));
  ASSERT_EQ(j.at("cases").size(), 2u);
  for (const auto& c : j.at("cases")) {
    const std::string protection = c.at("protection").get<std::string>();
    std::vector<double> efficiency, peak;
    std::size_t skids = 0, locks = 0, fired = 0, ran = 0;
    for (const auto& r : rows) {
      if (r.at("protection") != protection) continue;
      ASSERT_EQ(r.at("error"), "") << r.at("command");
      ++ran;
      efficiency.push_back(r.at("stopped") == "true" ? std::stod(r.at("braking_efficiency")) : 0.0);
      // Spec 8: the braking efficiency is S_ideal / S, and the row carries both distances.
      if (r.at("stopped") == "true")
        EXPECT_NEAR(std::stod(r.at("braking_efficiency")),
                    std::stod(r.at("ideal_stop_distance_m")) / std::stod(r.at("stop_distance_m")), 1e-12);
      peak.push_back(std::stod(r.at("peak_slip")));
      skids += std::stoi(r.at("deep_skid_count")) > 0;
      locks += r.at("wheel_locked") == "true";
      fired += std::stol(r.at("protection_activations")) > 0;
    }
    ASSERT_EQ(ran, 8u);
    // The csv's numbers are shortest round-trip texts, so the hand-computed percentiles are exact.
    EXPECT_DOUBLE_EQ(c.at("braking_efficiency").at("p5").get<double>(), percentile(efficiency, 0.05)) << protection;
    EXPECT_DOUBLE_EQ(c.at("braking_efficiency").at("p50").get<double>(), percentile(efficiency, 0.50)) << protection;
    EXPECT_DOUBLE_EQ(c.at("peak_slip").at("p95").get<double>(), percentile(peak, 0.95)) << protection;
    EXPECT_EQ(c.at("probability_deep_skid").at("events").get<std::size_t>(), skids);
    EXPECT_EQ(c.at("probability_wheel_lock").at("events").get<std::size_t>(), locks);
    EXPECT_EQ(c.at("probability_protection_fired").at("events").get<std::size_t>(), fired);
    EXPECT_DOUBLE_EQ(c.at("probability_deep_skid").at("p").get<double>(), skids / 8.0);
    if (protection == "off") EXPECT_EQ(fired, 0u);  // the protection cannot fire when it is off
  }

  // Row 7 (sample 7, the second mixed-runway sample, protection on) as its own `lgsim run` command.
  const auto& row = rows.at(7);
  EXPECT_EQ(row.at("runway"), "mixed");
  std::string cmd = row.at("command");
  ASSERT_EQ(cmd.rfind("lgsim run ", 0), 0u) << cmd;
  cmd = cmd.substr(std::string("lgsim ").size()) + " --out " + (dir / "row").string();
  const auto run = runLgsim(cmd);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = nlohmann::json::parse(test::readText(dir / "row/summary.json"));
  EXPECT_EQ(sweepNumberText(summary.at("peak_slip").get<double>()), row.at("peak_slip"));
  EXPECT_EQ(sweepNumberText(summary.at("braking_efficiency").get<double>()), row.at("braking_efficiency"));
  EXPECT_EQ(summary.at("controller").get<std::string>(), "pid");
}

TEST(RobustnessCommand, ABadControllerFileIsBadInputBeforeAnythingRuns) {
  test::TempDir dir("robustness");
  const std::string bad = dir.write("bad.yaml", "type: pid\nkp_Pa: [1, 2]\n");
  const auto o = runLgsim("robustness " + kScenarios + "dry.yaml --controller-file " + bad + " --samples 2 --out " +
                          (dir / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("bad.yaml:2"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(RobustnessStatistics, NotStoppedCountsAsZeroEfficiencyAndFailuresAreLeftOut) {
  std::vector<RobustnessOutcome> v(5);
  for (std::size_t k = 0; k < 4; ++k) {
    v[k].ok = true;
    v[k].stopped = true;
    v[k].braking_efficiency = 0.9 + 0.01 * k;
    v[k].peak_slip = 0.1 * (k + 1);
  }
  v[3].stopped = false;  // ran to the time limit
  v[3].braking_efficiency.reset();
  v[1].deep_skids = 2;
  v[1].deep_skids_avoidable = 0;
  v[4].error = "run failed: x";
  const RobustnessStatistics s = computeRobustnessStatistics(v);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.not_stopped, 1u);
  EXPECT_EQ(s.braking_efficiency.count, 4u);
  // sorted 0, 0.90, 0.91, 0.92: P50 at h = 1.5
  EXPECT_DOUBLE_EQ(s.braking_efficiency.p50, 0.905);
  EXPECT_DOUBLE_EQ(s.braking_efficiency.p5, 0.0 + 0.15 * 0.90);
  EXPECT_EQ(s.deep_skid.events, 1u);
  EXPECT_EQ(s.deep_skid_avoidable.samples, 1u);  // only one run reported the split
  EXPECT_EQ(s.deep_skid_avoidable.events, 0u);
}

TEST(RobustnessCsv, AFailedRunsRowHasEveryColumnAndItsErrorInTheErrorColumn) {
  const std::vector<RobustnessCase> cases = {{"c", false}};
  const std::vector<SweepSample> samples = drawRobustnessSamples(2, 2);
  std::vector<RobustnessOutcome> v(2);
  v[0].ok = true;
  v[0].stopped = true;
  v[0].braking_efficiency = 0.9;
  v[1].error = "run failed: slip -1.01, outside [-1, 1.1]";
  const std::string csv = robustnessCsv(cases, samples, v, {"lgsim run a", "lgsim run 'b, c'"});
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto header = csvFields(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(csvFields(line));
  ASSERT_EQ(rows.size(), 2u);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (const auto& r : rows) ASSERT_EQ(r.size(), header.size());
  EXPECT_EQ(rows[0][column("error")], "");
  EXPECT_EQ(rows[0][column("braking_efficiency")], "0.9");
  EXPECT_EQ(rows[1][column("error")], v[1].error);
  EXPECT_EQ(rows[1][column("protection_released_s")], "");
  EXPECT_EQ(rows[1][column("command")], "lgsim run 'b, c'");
}

TEST(RobustnessOutcome, ReadsTheAvoidableKeysWhenPresentAndFallsBackWithout) {
  nlohmann::json j = {{"stopped", true},     {"braking_efficiency", 0.95}, {"peak_slip", 0.4}, {"deep_skid_count", 2},
                      {"wheel_locked", true}, {"protection_activations", 3}};
  RobustnessOutcome o = robustnessOutcomeOf(j);
  EXPECT_FALSE(o.deep_skids_avoidable.has_value());
  EXPECT_FALSE(o.wheel_locks_avoidable.has_value());
  EXPECT_EQ(o.deep_skids, 2);
  j["deep_skids_avoidable"] = 1;
  j["wheel_locks_avoidable"] = false;
  j["friction_efficiency"] = 0.8;
  j["innovation_releases"] = 7;
  o = robustnessOutcomeOf(j);
  EXPECT_EQ(o.innovation_releases.value(), 7);
  EXPECT_EQ(o.deep_skids_avoidable.value(), 1);
  EXPECT_EQ(o.wheel_locks_avoidable.value(), 0);
  EXPECT_EQ(o.friction_efficiency.value(), 0.8);
}

// --- tuning: the baselines' vectors, the robustness term, controller files ---

TEST(TunableController, EachVectorRoundTripsAndTheShippedGuessesLieInTheBox) {
  const std::vector<ControllerParams> shipped = {AdrcParams{}, PbmParams{}, PidParams{}, LadrcParams{}};
  for (const auto& p : shipped) {
    const std::string type = controllerTypes()[p.index()];
    const auto& params = tunableParameters(type);
    const std::vector<double> v = tunableValues(p);
    ASSERT_EQ(v.size(), params.size()) << type;
    for (std::size_t k = 0; k < v.size(); ++k)
      EXPECT_TRUE(v[k] >= params[k].lower && v[k] <= params[k].upper) << type << " " << params[k].key;
    std::vector<double> w = v;
    for (double& x : w) x *= 1.5;
    EXPECT_EQ(tunableValues(withTunableValues(p, w)), w) << type;
    EXPECT_THROW((void)withTunableValues(p, std::vector<double>(v.size() + 1, 1.0)), std::invalid_argument);
    const PsoBounds b = tunableLogBounds(type);
    EXPECT_EQ(b.size(), v.size());
    EXPECT_NO_THROW(b.validate());
  }
  EXPECT_EQ(tunableControllerType("linear_adrc"), "ladrc");
  EXPECT_THROW((void)tunableControllerType("oracle"), std::invalid_argument);
}

TEST(TuningObjective, TheRobustTermIsTheMeanOrTheWorstOfThePerturbedPlantsAddedToTheNominalSum) {
  std::vector<Scenario> scenarios(4, loadScenarioFile(kScenarios + "dry.yaml", {"controller.type=pbm"}));
  TuningObjectiveSettings s;
  s.robust_cases = 2;
  std::vector<TuningCaseResult> cases(4);
  cases[0].fitness = 1.0;
  cases[1].fitness = 2.0;
  cases[2].fitness = 10.0;
  cases[3].fitness = 30.0;
  EXPECT_DOUBLE_EQ(TuningObjective(scenarios, s).combine(cases), 3.0 + 20.0);
  s.robust_combine = TuningRobustCombine::Worst;
  EXPECT_DOUBLE_EQ(TuningObjective(scenarios, s).combine(cases), 3.0 + 30.0);
  s.combine = TuningCombine::Worst;
  EXPECT_DOUBLE_EQ(TuningObjective(scenarios, s).combine(cases), 2.0 + 30.0);
  s.robust_cases = 4;  // no nominal scenario left
  EXPECT_THROW(TuningObjective(scenarios, s), std::invalid_argument);
  scenarios[1] = loadScenarioFile(kScenarios + "dry.yaml", {"controller.type=pid"});
  s.robust_cases = 0;
  EXPECT_THROW(TuningObjective(scenarios, s), std::invalid_argument);  // one controller type per tuning
}

TEST(ControllerFile, AWrittenFileLoadsAsTheSameController) {
  test::TempDir dir("controller_file");
  PbmParams p;
  p.kp_Pa_per_mps = 1234567.891;
  p.bias_creep_Pa_s = 3.3e6 / 7.0;
  const std::string f = (dir / "c.yaml").string();
  writeControllerFile(f, p, "a comment");
  const Scenario sc = loadScenarioFile(kScenarios + "dry.yaml", controllerFileOverrides(f));
  const auto* q = std::get_if<PbmParams>(&sc.brakes.controller.params);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(tunableValues(*q), tunableValues(p));
  EXPECT_EQ(q->initial_bias_fraction, p.initial_bias_fraction);
  // The torque form with its release thresholds and the shared keys (taper, radius) round-trips to the bit.
  AdrcTorqueParams t;
  t.k1 = 57.089526309820343;
  t.release_innovation_radps = 1.0 / 3.0;
  t.release_innovation_slip = 0.01;
  ControllerConfig shared;
  shared.slip_ref_taper_speed_mps = 10.0;
  shared.wheel_radius_m = 0.358;
  const std::string ft = (dir / "t.yaml").string();
  writeControllerFile(ft, t, shared, "");
  const Scenario st = loadScenarioFile(kScenarios + "dry.yaml", controllerFileOverrides(ft));
  const auto* tq = std::get_if<AdrcTorqueParams>(&st.brakes.controller.params);
  ASSERT_NE(tq, nullptr);
  EXPECT_EQ(tq->k1, t.k1);
  EXPECT_EQ(tq->release_innovation_radps, t.release_innovation_radps);
  EXPECT_EQ(tq->release_innovation_slip, t.release_innovation_slip);
  EXPECT_EQ(st.brakes.controller.slip_ref_taper_speed_mps, 10.0);
  EXPECT_EQ(st.brakes.controller.wheel_radius_m, 0.358);
  // An ADRC gains file has no type: it is an adrc controller file.
  const auto adrc = controllerFileOverrides(std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml");
  EXPECT_EQ(adrc.front(), "controller.type=adrc");
}

TEST(TuneCommand, ABaselineIsTunedWithTheRobustTermAndItsResultRuns) {
  test::TempDir dir("tune_baseline");
  const auto t = runLgsim("tune " + kScenarios + "dry.yaml --controller pbm --particles 2 --iterations 1 --robust-samples 1 --one-tire-law "
                          "--threads 1 --out " + (dir / "tune").string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const nlohmann::json j = nlohmann::json::parse(test::readText(dir / "tune/summary.json"));
  EXPECT_EQ(j.at("controller"), "pbm");
  EXPECT_EQ(j.at("scenarios").size(), 2u);  // the nominal scenario and one perturbed plant
  EXPECT_TRUE(j.at("best_gains").contains("kp_Pa_per_mps"));
  const auto r = runLgsim("run " + kScenarios + "dry.yaml --controller-file " + (dir / "tune/best_controller.yaml").string() +
                          " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(test::readText(dir / "run/summary.json"));
  EXPECT_EQ(s.at("controller"), "pbm");
  // The table3 box is the ADRC's only.
  EXPECT_EQ(runLgsim("tune " + kScenarios + "dry.yaml --controller pid --bounds table3 --out " + (dir / "x").string()).exit_code, 2);
}

}  // namespace
}  // namespace lgsim
