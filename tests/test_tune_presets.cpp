// `lgsim tune` with no set-up options gives a working controller (issue 13, "Outputs and options a user trips
// over"): its defaults are `--preset default`, the set-up that produced the shipped gains (wide log10 bounds,
// canonical compensation, IAE with skid, lock and recovery penalties, both tire laws, down to 4 m/s), while the
// paper's literal set-up (Table 3, printed compensation, ITAE) is `--preset paper`, whose best gains brake
// timidly. Each tuning here has a tiny budget; the gains it writes are then run as `lgsim run --gains` would.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "controller/adrc.hpp"
#include "support/files.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::runLgsim;
using test::scenarioYaml;
using test::TempDir;

/// Tunes on `scenario` with `options`, then runs the scenario with the tuned gains; returns its braking efficiency.
double efficiencyOfTunedGains(const TempDir& dir, const std::string& scenario, const std::string& tag,
                              const std::string& options) {
  const auto tuned = runLgsim("tune " + scenario + " " + options + " --out " + (dir / tag).string());
  EXPECT_EQ(tuned.exit_code, 0) << tuned.output;
  if (tuned.exit_code != 0) return 0.0;
  const auto run = runLgsim("run " + scenario + " --gains " + (dir / tag / "best_gains.yaml").string() + " --out " +
                            (dir / (tag + "_run")).string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  if (run.exit_code != 0) return 0.0;
  const nlohmann::json s = nlohmann::json::parse(readText(dir / (tag + "_run") / "summary.json"));
  EXPECT_TRUE(s.at("braking_efficiency").is_number()) << s.dump(2);  // null: the aircraft did not stop
  return s.at("braking_efficiency").is_number() ? s.at("braking_efficiency").get<double>() : 0.0;
}

TEST(TunePresets, TheDefaultSetUpGivesABrakingControllerAndThePapersDoesNot) {
  TempDir dir("tune_presets");
  const std::string dry = dir.write("dry.yaml", scenarioYaml("preset_dry", "runway: {segments: [{from_m: 0, condition: dry}]}\n"
                                                                           "controller: {type: adrc}\n"));
  // 8 particles x 4 iterations, about 2 s: with it the paper preset reaches efficiency 0.52 and the default 0.99
  // (seed 1; seeds 2 and 4 give 0.99 too, seed 3 0.78: a budget this small can miss).
  const std::string budget = "--particles 8 --iterations 4 --seed 1 --model reduced";
  const double by_default = efficiencyOfTunedGains(dir, dry, "default", budget);
  const double by_paper = efficiencyOfTunedGains(dir, dry, "paper", budget + " --preset paper");
  EXPECT_GT(by_default, 0.9);
  EXPECT_LT(by_paper, 0.8);  // the paper's set-up at the same budget: the timid braking the issue reported
  // An option given on the command line overrides its preset's value: the paper preset with wide bounds is the
  // default set-up's search space and compensation (recorded in the summary).
  const auto wide = runLgsim("tune " + dry + " " + budget + " --preset paper --bounds wide --out " + (dir / "pw").string());
  ASSERT_EQ(wide.exit_code, 0) << wide.output;
  const nlohmann::json s = nlohmann::json::parse(readText(dir / "pw" / "summary.json"));
  EXPECT_EQ(s.at("bounds"), "wide");
  EXPECT_EQ(s.at("compensation"), "canonical");
  EXPECT_EQ(s.at("fitness"), "itae");  // still the paper's
}

// `--refine-around FILE` searches log10(value) +- span around the file's tuned values and starts one particle
// there, so the best it reports is never worse than the file itself (the issue's "tune on the reduced model first
// and refine on the multibody model").
TEST(TunePresets, ARefinementStaysInItsBoxAndEndsNoWorseThanItsStart) {
  TempDir dir("tune_refine");
  const std::string dry = dir.write("dry.yaml", scenarioYaml("refine_dry", "runway: {segments: [{from_m: 0, condition: dry}]}\n"
                                                                           "controller: {type: adrc}\n"));
  const std::string shipped = std::string(LGSIM_SOURCE_DIR) + "/controller/gains/adrc_default.yaml";
  const auto tuned = runLgsim("tune " + dry + " --particles 3 --iterations 2 --model reduced --one-tire-law "
                              "--refine-around " + shipped + " --refine-span 0.1 --out " + (dir / "r").string());
  ASSERT_EQ(tuned.exit_code, 0) << tuned.output;
  const nlohmann::json s = nlohmann::json::parse(readText(dir / "r" / "summary.json"));
  EXPECT_LE(s.at("best_fitness").get<double>(), s.at("refine_start_fitness").get<double>());
  const AdrcParams shipped_params;  // = adrc_default.yaml (tests/test_tuning.cpp keeps the two equal)
  const std::map<std::string, double> centre = {{"k1", shipped_params.k1}, {"k2", shipped_params.k2},
                                                {"beta01", shipped_params.beta01}, {"beta02", shipped_params.beta02},
                                                {"beta03", shipped_params.beta03}};
  for (const auto& [key, value] : centre) {
    const double g = s.at("best_gains").at(key).get<double>();
    EXPECT_GE(g, value * std::pow(10.0, -0.1) * (1 - 1e-12)) << key;
    EXPECT_LE(g, value * std::pow(10.0, 0.1) * (1 + 1e-12)) << key;
  }
}

TEST(TunePresets, HelpShowsEveryDefaultAndBothPresets) {
  const auto help = runLgsim("tune --help");
  ASSERT_EQ(help.exit_code, 0);
  for (const std::string text : {"=default", "=wide", "=iae", "=30", "paper", "table3", "--one-tire-law", "--resume"})
    EXPECT_NE(help.output.find(text), std::string::npos) << text << " in\n" << help.output;
}

}  // namespace
}  // namespace lgsim
