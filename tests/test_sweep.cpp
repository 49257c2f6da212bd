// Monte Carlo sweeps (`lgsim sweep`, scenarios/run/sweep.hpp): the distributions have the support and moments
// they claim (closed forms over many draws), a swept point is exactly the `lgsim run` with the same keys, the
// samples do not depend on the thread count, a bad --vary key is bad input before anything runs, and the keys
// the robustness set needs (plant Kb scale, mass, CG height) and the protection counter do what they say.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/pacejka.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/io/sweep_vary.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/run/sweep.hpp"
#include "tests/support/files.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(LGSIM_SOURCE_DIR) + "/scenarios/";

using Outcome = test::CliOutcome;
using test::runLgsim;

std::string readFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// samples.csv as rows of column -> text (no quoted fields in the rows these tests read).
std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> header;
  {
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) header.push_back(cell);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(f, line)) {
    std::map<std::string, std::string> row;
    std::size_t start = 0;
    for (const auto& h : header) {
      const std::size_t comma = line.find(',', start);
      row[h] = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      start = comma == std::string::npos ? line.size() : comma + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgsim_sweep_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// --- distributions: support and moments over many draws (standard errors, not timing) ---

std::vector<double> draws(const std::string& vary, int n, std::uint64_t seed = 11) {
  const SweepVariable v = parseSweepVariable(vary);
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    SweepRandom r(seed, static_cast<std::uint64_t>(i));
    x.push_back(std::stod(drawSweepValue(v.distribution, r)));
  }
  return x;
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double variance(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size() - 1);
}

constexpr int kDraws = 40000;

TEST(SweepDistributions, UniformHasItsSupportMeanAndVariance) {
  const auto x = draws("k=uniform(2,5)", kDraws);
  for (double v : x) {
    ASSERT_GE(v, 2.0);
    ASSERT_LE(v, 5.0);
  }
  // Mean 3.5, variance (b - a)^2 / 12 = 0.75; 5 standard errors (se of the variance: sqrt((mu4 - s^4) / n),
  // mu4 = (b - a)^4 / 80 for the uniform).
  const double se_mean = std::sqrt(0.75 / kDraws);
  const double se_var = std::sqrt((81.0 / 80.0 - 0.75 * 0.75) / kDraws);
  EXPECT_NEAR(mean(x), 3.5, 5 * se_mean);
  EXPECT_NEAR(variance(x), 0.75, 5 * se_var);
  // Fills its support: the extremes of 40000 draws are within 1e-3 of the ends.
  EXPECT_LT(*std::min_element(x.begin(), x.end()), 2.001);
  EXPECT_GT(*std::max_element(x.begin(), x.end()), 4.999);
}

TEST(SweepDistributions, NormalHasItsMeanSpreadAndOneSigmaMass) {
  const auto x = draws("k=normal(1,2)", kDraws);
  const double se_mean = 2.0 / std::sqrt(kDraws);
  const double se_var = std::sqrt(2.0 * 16.0 / kDraws);  // (mu4 - s^4) = 2 s^4 for a normal
  EXPECT_NEAR(mean(x), 1.0, 5 * se_mean);
  EXPECT_NEAR(variance(x), 4.0, 5 * se_var);
  // P(|x - mean| < sd) = erf(1/sqrt 2) = 0.682689...
  int inside = 0;
  for (double v : x) inside += std::abs(v - 1.0) < 2.0;
  const double p = 0.6826894921370859;
  EXPECT_NEAR(inside / static_cast<double>(kDraws), p, 5 * std::sqrt(p * (1 - p) / kDraws));
}

TEST(SweepDistributions, LogUniformIsUniformInTheLogarithm) {
  const auto x = draws("k=loguniform(1,100)", kDraws);
  std::vector<double> lg;
  for (double v : x) {
    ASSERT_GE(v, 1.0);
    ASSERT_LE(v, 100.0);
    lg.push_back(std::log10(v));
  }
  // log10 x uniform on [0, 2]: mean 1, variance 4/12; the mean of x itself is 99 / ln(100).
  EXPECT_NEAR(mean(lg), 1.0, 5 * std::sqrt((4.0 / 12.0) / kDraws));
  EXPECT_NEAR(variance(lg), 4.0 / 12.0, 5 * std::sqrt((16.0 / 80.0 - (4.0 / 12.0) * (4.0 / 12.0)) / kDraws));
  const double mean_x = 99.0 / std::log(100.0);
  const double var_x = (100.0 * 100.0 - 1.0) / (2.0 * std::log(100.0)) - mean_x * mean_x;
  EXPECT_NEAR(mean(x), mean_x, 5 * std::sqrt(var_x / kDraws));
}

TEST(SweepDistributions, ListDrawsEachValueEquallyOften) {
  const SweepVariable v = parseSweepVariable("runway.segments[0].condition=[dry, wet, ice]");
  ASSERT_EQ(v.distribution.values, (std::vector<std::string>{"dry", "wet", "ice"}));
  std::map<std::string, int> count;
  for (int i = 0; i < kDraws; ++i) {
    SweepRandom r(5, static_cast<std::uint64_t>(i));
    ++count[drawSweepValue(v.distribution, r)];
  }
  ASSERT_EQ(count.size(), 3u);
  const double p = 1.0 / 3.0;
  for (const auto& [value, n] : count) EXPECT_NEAR(n / static_cast<double>(kDraws), p, 5 * std::sqrt(p * (1 - p) / kDraws)) << value;
}

TEST(SweepDistributions, MalformedArgumentsAreBadInput) {
  for (const char* bad : {"k", "=uniform(1,2)", "k=uniform(2,1)", "k=uniform(1)", "k=gauss(0,1)", "k=normal(0,-1)",
                          "k=loguniform(0,1)", "k=[]", "k=uniform(1,x)", "k=uniform(1,2"}) {
    EXPECT_THROW((void)parseSweepVariable(bad), InputError) << bad;
  }
}

TEST(SweepDistributions, ADrawIsTheExactNumberTheScenarioReads) {
  // The override text reads back as the same double (shortest round-trip form).
  SweepRandom r(3, 0);
  for (int k = 0; k < 1000; ++k) {
    const double x = r.uniform(62.0, 82.0);
    EXPECT_EQ(std::stod(sweepNumberText(x)), x);
  }
}

TEST(SweepStatistics, QuantilesAndWilsonIntervalsHaveTheirClosedForms) {
  std::vector<double> v;
  for (int k = 101; k >= 1; --k) v.push_back(k);  // unsorted on purpose
  const SweepQuantiles q = sweepQuantiles(v);
  EXPECT_DOUBLE_EQ(q.p5, 6.0);  // type 7: 1 + 0.05 * 100
  EXPECT_DOUBLE_EQ(q.p50, 51.0);
  EXPECT_DOUBLE_EQ(q.p95, 96.0);
  const SweepQuantiles two = sweepQuantiles({0.0, 10.0});
  EXPECT_DOUBLE_EQ(two.p5, 0.5);
  // 0 of n: the interval is [0, z^2 / (n + z^2)].
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const SweepProbability none = sweepProbability(0, 8);
  EXPECT_EQ(none.p, 0.0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, z2 / (8.0 + z2), 1e-15);
}

// --- the plan: reproducible per sample ---

TEST(SweepPlan, ASampleDependsOnTheSeedAndItsIndexOnly) {
  SweepSettings s;
  s.vary = {parseSweepVariable("initial.speed_mps=uniform(62,82)")};
  s.robustness = true;
  s.samples = 10;
  s.seed = 4;
  const SweepPlan ten = drawSweepPlan(s);
  s.samples = 3;
  const SweepPlan three = drawSweepPlan(s);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(ten.samples[i].overrides, three.samples[i].overrides);
  s.seed = 5;
  EXPECT_NE(drawSweepPlan(s).samples[0].overrides, three.samples[0].overrides);
  // The runway layouts come in equal shares: dry, wet, ice, mixed, dry, ...
  const std::size_t runway = std::find(ten.columns.begin(), ten.columns.end(), "runway") - ten.columns.begin();
  EXPECT_EQ(ten.samples[0].values[runway], "dry");
  EXPECT_EQ(ten.samples[3].values[runway], "mixed");
  EXPECT_EQ(ten.samples[4].values[runway], "dry");
}

TEST(SweepPlan, EveryRobustnessSampleLoadsWithItsDrawsInPlace) {
  SweepSettings s;
  s.robustness = true;
  s.samples = 8;
  const SweepPlan plan = drawSweepPlan(s);
  const Scenario nominal = loadScenarioFile(kScenarios + "paper_mixed_runway.yaml");
  for (const auto& sample : plan.samples) {
    const Scenario sc = loadScenarioFile(kScenarios + "paper_mixed_runway.yaml", sample.overrides);
    const auto& a = sc.setup.aircraft;
    EXPECT_GE(a.brake.delay_s, 0.003);
    EXPECT_LE(a.brake.delay_s, 0.010);
    EXPECT_GE(a.mass_kg, 12000.0);
    EXPECT_LE(a.mass_kg, 15000.0);
    EXPECT_LE(std::abs(a.geometry.cg_height_m - nominal.setup.aircraft.geometry.cg_height_m), 0.1 + 1e-12);
    const double kb_scale = a.brake.torque_gain_Nm_per_Pa / nominal.setup.aircraft.brake.torque_gain_Nm_per_Pa;
    EXPECT_GE(kb_scale, 0.8 - 1e-12);
    EXPECT_LE(kb_scale, 1.2 + 1e-12);
    // The controllers keep the nominal valve and Kb.
    EXPECT_EQ(sc.brakes.nominal_valve.torque_gain_Nm_per_Pa, nominal.setup.aircraft.brake.torque_gain_Nm_per_Pa);
    EXPECT_EQ(sc.brakes.nominal_valve.delay_s, nominal.setup.aircraft.brake.delay_s);
    EXPECT_FALSE(sc.brakes.sensors.ideal);
    EXPECT_EQ(sc.brakes.sensors.ground_speed, GroundSpeedSource::NoseWheel);
    EXPECT_GE(sc.setup.initial.speed_mps, 62.0);
    EXPECT_LE(sc.setup.initial.speed_mps, 82.0);
    // Each segment keeps its named condition's B and C; D is scaled by 0.85-1.15.
    for (const auto& seg : sc.setup.runway.segments()) {
      PacejkaCoefficients named;
      bool found = false;
      for (const char* c : {"dry", "wet", "ice"}) {
        PacejkaCoefficients n;
        (void)findNamedCondition(c, n);
        if (n.B == seg.tire.B && n.C == seg.tire.C) {
          named = n;
          found = true;
        }
      }
      ASSERT_TRUE(found);
      EXPECT_GE(seg.tire.D / named.D, 0.85 - 1e-12);
      EXPECT_LE(seg.tire.D / named.D, 1.15 + 1e-12);
    }
  }
}

// --- the scenario keys the robustness set needs ---

TEST(SweepScenarioKeys, TorqueGainScaleAndAircraftOverridesChangeThePlantOnly) {
  const Scenario nominal = loadScenarioFile(kScenarios + "dry.yaml");
  const Scenario sc = loadScenarioFile(kScenarios + "dry.yaml", {"brakes.torque_gain_scale=1.2",
                                                                  "aircraft_overrides.mass_kg=13000",
                                                                  "aircraft_overrides.cg_height_offset_m=-0.1"});
  EXPECT_DOUBLE_EQ(sc.setup.aircraft.brake.torque_gain_Nm_per_Pa, 1.2 * nominal.setup.aircraft.brake.torque_gain_Nm_per_Pa);
  EXPECT_EQ(sc.brakes.nominal_valve.torque_gain_Nm_per_Pa, nominal.setup.aircraft.brake.torque_gain_Nm_per_Pa);
  EXPECT_EQ(sc.setup.aircraft.mass_kg, 13000.0);
  EXPECT_DOUBLE_EQ(sc.setup.aircraft.geometry.cg_height_m, nominal.setup.aircraft.geometry.cg_height_m - 0.1);
  EXPECT_THROW((void)loadScenarioFile(kScenarios + "dry.yaml", {"brakes.torque_gain_scale=3"}), InputError);
  EXPECT_THROW((void)loadScenarioFile(kScenarios + "dry.yaml", {"aircraft_overrides.mass_kg=100"}), InputError);
  EXPECT_THROW((void)loadScenarioFile(kScenarios + "dry.yaml", {"aircraft_overrides.cg_height_offset_m=-2"}), InputError);
  EXPECT_THROW((void)loadScenarioFile(kScenarios + "dry.yaml", {"aircraft_overrides.fuel_kg=1"}), InputError);
}

TEST(SweepScenarioKeys, ALighterAircraftHasAShorterPhysicalLimitAndTheSameStaticNoseShare) {
  // Lighter plant, same Kb: the ideal stop (every braked wheel at peak mu) scales with the weight it carries
  // against drag and thrust that do not, so S_ideal drops; the static nose share a / (a + b) does not move.
  const RunResult heavy = runScenario(loadScenarioFile(kScenarios + "dry.yaml"));
  const RunResult light = runScenario(loadScenarioFile(kScenarios + "dry.yaml", {"aircraft_overrides.mass_kg=12000"}));
  EXPECT_LT(light.summary["ideal_stop_distance_m"].get<double>(), heavy.summary["ideal_stop_distance_m"].get<double>());
  EXPECT_NEAR(light.summary["nose_load_mean_N"].get<double>() / heavy.summary["nose_load_mean_N"].get<double>(), 12000.0 / 15000.0, 0.1);
}

TEST(SweepScenarioKeys, ProtectionActivationsCountTheLatchedReleases) {
  // Bang-bang on wet locks the wheel (README table): the protection fires; switched off, it cannot.
  const RunResult on = runScenario(loadScenarioFile(kScenarios + "wet.yaml", {"controller.type=bang_bang"}));
  const RunResult off = runScenario(loadScenarioFile(kScenarios + "wet.yaml", {"controller.type=bang_bang",
                                                                                "anti_skid.locked_wheel_protection=false"}));
  EXPECT_GE(on.summary["protection_activations"].get<long>(), 1);
  EXPECT_EQ(off.summary["protection_activations"].get<long>(), 0);
  EXPECT_TRUE(off.summary["wheel_locked"].get<bool>());
  // The oracle on dry never comes near a lock.
  const RunResult oracle = runScenario(loadScenarioFile(kScenarios + "dry.yaml"));
  EXPECT_EQ(oracle.summary["protection_activations"].get<long>(), 0);
}

// --- the command ---

TEST_F(SweepCli, ASweptPointIsExactlyTheSingleRunWithTheSameKeys) {
  const fs::path out = dir_ / "sweep";
  const Outcome o = runLgsim("sweep " + kScenarios + "dry.yaml --set controller.type=adrc"
                             " --vary 'initial.speed_mps=uniform(62,82)' --vary 'brakes.valve_lag_s=[0.01,0.02]'"
                             " --samples 3 --seed 9 --threads 2 --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto rows = readCsv(out / "samples.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.at("error"), "");
    const fs::path single = dir_ / ("run" + row.at("index"));
    const Outcome r = runLgsim("run " + kScenarios + "dry.yaml --set controller.type=adrc --set initial.speed_mps=" +
                               row.at("initial.speed_mps") + " --set brakes.valve_lag_s=" + row.at("brakes.valve_lag_s") +
                               " --out " + single.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto summary = nlohmann::json::parse(readFile(single / "summary.json"));
    for (const char* k : {"stop_distance_m", "braking_efficiency", "slip_in_band_fraction", "peak_slip",
                          "nose_load_peak_N", "main_load_peak_N"})
      EXPECT_EQ(std::stod(row.at(k)), summary[k].get<double>()) << k;
    EXPECT_EQ(row.at("stopped"), summary["stopped"].get<bool>() ? "true" : "false");
    EXPECT_EQ(std::stoi(row.at("deep_skid_count")), summary["deep_skid_count"].get<int>());
    EXPECT_EQ(std::stol(row.at("protection_activations")), summary["protection_activations"].get<long>());
  }
  const auto stats = nlohmann::json::parse(readFile(out / "statistics.json"));
  EXPECT_EQ(stats["samples"].get<int>(), 3);
  EXPECT_EQ(stats["failed_samples"].get<int>(), 0);
}

// A --vary list may name files: each sample loads the scenario with its drawn gains file, so a row is the single run
// with that file (and the two files, whose k1 differ about fivefold, give two different landings), and its parameter
// column names the file it ran.
TEST_F(SweepCli, AVaryListOfGainsFilesRunsEachRowWithItsFile) {
  const std::string gains = readFile(std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml");
  const std::string from = "k1: 1470.44033";
  ASSERT_NE(gains.find(from), std::string::npos);
  const fs::path a = dir_ / "gains_a.yaml", b = dir_ / "gains_b.yaml";
  { std::ofstream(a) << gains; }
  { std::ofstream(b) << std::string(gains).replace(gains.find(from), from.size(), "k1: 300"); }
  // 16 samples, each file drawn with probability 1/2: both appear but for a chance of 2^-15.
  const fs::path out = dir_ / "sweep";
  const Outcome o = runLgsim("sweep " + kScenarios + "dry.yaml --set controller.type=adrc --vary 'controller.gains_file=[" +
                             a.string() + "," + b.string() + "]' --samples 16 --seed 4 --threads 2 --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::map<std::string, nlohmann::json> single;  // the file's own run
  for (const fs::path& file : {a, b}) {
    const fs::path run = dir_ / ("run_" + file.stem().string());
    const Outcome r = runLgsim("run " + kScenarios + "dry.yaml --set controller.type=adrc --set controller.gains_file=" +
                               file.string() + " --out " + run.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    single[file.string()] = nlohmann::json::parse(readFile(run / "summary.json"));
  }
  ASSERT_NE(single[a.string()]["stop_distance_m"], single[b.string()]["stop_distance_m"]);
  std::map<std::string, int> rows_of;
  for (const auto& row : readCsv(out / "samples.csv")) {
    ASSERT_EQ(row.at("error"), "");
    const std::string file = row.at("controller.gains_file");
    ASSERT_EQ(single.count(file), 1u) << file;
    ++rows_of[file];
    for (const char* k : {"stop_distance_m", "braking_efficiency", "peak_slip"})
      EXPECT_EQ(std::stod(row.at(k)), single[file][k].get<double>()) << file << " " << k;
  }
  EXPECT_GT(rows_of[a.string()], 0);
  EXPECT_GT(rows_of[b.string()], 0);
}

TEST_F(SweepCli, SamplesCsvIsByteIdenticalForOneAndTwoThreads) {
  const std::string common = "sweep " + kScenarios + "dry.yaml --robustness --vary 'controller.slip_ref=uniform(0.08,0.12)'"
                             " --samples 8 --seed 21 --set end.time_max_s=40 --out ";
  const Outcome one = runLgsim(common + (dir_ / "one").string() + " --threads 1");
  const Outcome two = runLgsim(common + (dir_ / "two").string() + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::string a = readFile(dir_ / "one" / "samples.csv");
  EXPECT_EQ(a, readFile(dir_ / "two" / "samples.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 9);  // header and 8 rows
}

TEST_F(SweepCli, ABadVaryKeyOrSupportIsExitTwoBeforeAnythingRuns) {
  for (const std::string vary : {"'controller.no_such_key=uniform(1,2)'", "'initial.speed_mps=uniform(50,500)'",
                                 "'runway.segments[0].condition=[dry,mud]'", "'initial.speed_mps=triangle(1,2)'"}) {
    const fs::path out = dir_ / "bad";
    const Outcome o = runLgsim("sweep " + kScenarios + "dry.yaml --vary " + vary + " --samples 2 --out " + out.string());
    EXPECT_EQ(o.exit_code, 2) << vary << ": " << o.output;
    EXPECT_NE(o.output.find("lgsim: error:"), std::string::npos) << o.output;
    EXPECT_FALSE(fs::exists(out)) << vary;
  }
  // Nothing to sweep.
  EXPECT_EQ(runLgsim("sweep " + kScenarios + "dry.yaml --samples 2 --out " + (dir_ / "none").string()).exit_code, 2);
}

TEST_F(SweepCli, ADrawOutsideTheKeysRangeIsThatSamplesErrorNotTheSweeps) {
  // A normal's tail: lag ~ N(0.5 ms, 10 ms) is below the key's 0.1 ms minimum for about half the samples.
  const fs::path out = dir_ / "tail";
  const Outcome o = runLgsim("sweep " + kScenarios + "dry.yaml --vary 'brakes.valve_lag_s=normal(0.0005,0.01)'"
                             " --samples 12 --seed 2 --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto stats = nlohmann::json::parse(readFile(out / "statistics.json"));
  const std::string csv = readFile(out / "samples.csv");
  std::size_t failed = 0, pos = 0;
  while ((pos = csv.find("bad input:", pos)) != std::string::npos) ++failed, ++pos;
  EXPECT_GT(failed, 0u);
  EXPECT_EQ(stats["failed_samples"].get<std::size_t>(), failed);
}

}  // namespace
}  // namespace lgsim
