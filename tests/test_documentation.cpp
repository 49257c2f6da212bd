// The README documents every output a user reads: each key of summary.json (ground and touchdown starts, both
// models) and each column of compare.csv appears in README.md in backticks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scenarios/run/runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

std::string readme() { return test::readText(std::filesystem::path(LGSIM_SOURCE_DIR) / "README.md"); }

void expectDocumented(const nlohmann::json& summary, const std::string& text, const std::string& what) {
  for (const auto& [key, value] : summary.items())
    EXPECT_NE(text.find("`" + key + "`"), std::string::npos) << what << ": summary key '" << key << "' is not in the README";
}

TEST(Documentation, EverySummaryKeyOfBothModelsAndBothStartsIsInTheReadme) {
  const std::string text = readme();
  Scenario reduced = test::landing(test::mixedRunway(), "reduced");
  reduced.setup.end.time_max_s = 3.0;
  expectDocumented(runScenario(reduced).summary, text, "reduced");
  Scenario touchdown = test::touchdown(test::uniformRunway("dry"));
  touchdown.setup.end.time_max_s = 0.5;
  expectDocumented(runScenario(touchdown).summary, text, "multibody touchdown");
  Scenario three_d = test::landing(test::uniformRunway("dry"), "multibody3d");
  three_d.setup.end.time_max_s = 0.5;
  expectDocumented(runScenario(three_d).summary, text, "multibody3d");
}

TEST(Documentation, EveryTimeseriesColumnOfThe3dModelIsInTheReadme) {
  const std::string text = readme();
  Scenario sc = test::landing(test::uniformRunway("dry"), "multibody3d");
  sc.setup.end.time_max_s = 0.05;
  for (const std::string& col : runScenario(sc).record.extra_columns)
    EXPECT_NE(text.find("`" + col + "`"), std::string::npos) << "timeseries.csv column '" << col << "' is not in the README";
}

TEST(Documentation, EveryCompareCsvColumnIsInTheReadme) {
  const std::string text = readme();
  test::TempDir dir;
  const std::string file = (dir.path() / "s.yaml").string();
  std::ofstream(file) << test::scenarioYaml("doc", "runway:\n  segments:\n    - {from_m: 0, condition: dry}\nend: {time_max_s: 1}\n");
  const auto out = dir.path() / "cmp";
  ASSERT_EQ(test::runLgsim("compare " + file + " --controllers oracle --out " + out.string()).exit_code, 0);
  std::istringstream csv(test::readText(out / "compare.csv"));
  std::string header;
  std::getline(csv, header);
  std::istringstream cols(header);
  for (std::string col; std::getline(cols, col, ',');)
    EXPECT_NE(text.find(col), std::string::npos) << "compare.csv column '" << col << "' is not in the README";
}

}  // namespace
}  // namespace lgsim
