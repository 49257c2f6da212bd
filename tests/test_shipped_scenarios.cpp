// The shipped scenario files (scenarios/*.yaml): each loads, runs with its own model and controller to a finite
// summary, and reproduces the figures the README prints for it, to the printed digit (|measured - printed| <= half
// a unit of the last printed digit). The figures are read from README.md itself, so the test checks what a reader
// sees: the table of "Measured: the oracle on the reduced model" (oracle stop, S_ideal, efficiency, stop time, slip
// in band, deep skids, locked; not the real-time factor, which is the machine's), the limits that section states in
// its text, and the table of "Models agree where they should" (reduced, reduced with the relaxation-length tire in
// brackets, multibody by `--set model=multibody`, and the difference).
// The physics suites never load these files (they build their set-ups in code, tests/support/setups.hpp), so this
// is the one suite that changes when a shipped file or the README's figures change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <optional>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "models/landing_model.hpp"
#include "models/physical_limit.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/files.hpp"

namespace lgsim {
namespace {

namespace fs = std::filesystem;

const fs::path kSource(LGSIM_SOURCE_DIR);

// --------------------------------------------------------------------------------------- the shipped files
std::vector<std::string> shippedScenarioFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kSource / "scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}
std::string stemOf(const std::string& file) { return fs::path(file).stem().string(); }

// ------------------------------------------------------------------------------------- the README's figures
/// A number as the README prints it: its value and half a unit of its last printed digit.
struct Printed {
  double value = 0.0;
  double half_unit = 0.5;
  std::string text;
};

/// The number at the start of `cell` ("431.3 (431.0)" -> 431.3, "+1.5 %" -> 1.5), if any.
std::optional<Printed> leadingNumber(const std::string& cell) {
  static const std::regex number(R"(^\s*([+-]?[0-9]+(?:\.([0-9]+))?))");
  std::smatch m;
  if (!std::regex_search(cell, m, number)) return std::nullopt;
  Printed p;
  p.text = m[1].str();
  p.value = std::stod(p.text);
  p.half_unit = 0.5 * std::pow(10.0, -static_cast<double>(m[2].length()));
  return p;
}
/// The number in brackets after the first one ("431.3 (431.0)" -> 431.0), if the brackets hold a number.
std::optional<Printed> bracketedNumber(const std::string& cell) {
  static const std::regex bracket(R"(\(\s*([+-]?[0-9]+(?:\.[0-9]+)?)\s*\))");
  std::smatch m;
  if (!std::regex_search(cell, m, bracket)) return std::nullopt;
  return leadingNumber(m[1].str());
}

std::vector<std::string> readmeLines() {
  std::istringstream in(test::readText(kSource / "README.md"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The lines of the README section under `heading` (a whole line, e.g. "## Models agree where they should"),
/// up to the next heading of any level. Empty if there is no such heading.
std::vector<std::string> readmeSection(const std::string& heading) {
  const std::vector<std::string> lines = readmeLines();
  std::vector<std::string> out;
  const auto at = std::find(lines.begin(), lines.end(), heading);
  if (at == lines.end()) return out;
  for (auto it = at + 1; it != lines.end() && it->rfind("#", 0) != 0; ++it) out.push_back(*it);
  return out;
}

std::vector<std::string> tableCells(std::string line) {
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  line = trim(line);
  if (!line.empty() && line.front() == '|') line.erase(0, 1);
  if (!line.empty() && line.back() == '|') line.pop_back();
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, '|');) cells.push_back(trim(c));
  return cells;
}

/// The first table of a README section: scenario name -> (column header -> cell).
using Table = std::map<std::string, std::map<std::string, std::string>>;
Table readmeTable(const std::string& heading, std::vector<std::string>* header_out = nullptr) {
  Table table;
  std::vector<std::string> header;
  bool in_table = false;
  for (const std::string& line : readmeSection(heading)) {
    const std::size_t first = line.find_first_not_of(" \t");
    const bool is_row = first != std::string::npos && line[first] == '|';
    if (!is_row) {
      if (in_table) break;  // the end of the first table
      continue;
    }
    const std::vector<std::string> cells = tableCells(line);
    if (!in_table) {
      header = cells;
      in_table = true;
      continue;
    }
    if (!cells.empty() && cells[0].find_first_not_of("-: ") == std::string::npos) continue;  // |---|---|
    auto& row = table[cells.at(0)];
    for (std::size_t i = 1; i < cells.size() && i < header.size(); ++i) row[header[i]] = cells[i];
  }
  if (header_out != nullptr) *header_out = header;
  return table;
}

const std::string kOracleSection = "## Measured: the oracle on the reduced model";
const std::string kModelsSection = "## Models agree where they should";

const Table& oracleTable() {
  static const Table t = readmeTable(kOracleSection);
  return t;
}
const Table& modelsTable() {
  static const Table t = readmeTable(kModelsSection);
  return t;
}

int figures_compared = 0;  // in the running test

/// |measured - printed| <= half a unit of the last printed digit (and a hair for the decimal conversion).
void expectAsPrinted(double measured, const Printed& printed, const std::string& what) {
  ++figures_compared;
  EXPECT_LE(std::abs(measured - printed.value), printed.half_unit * (1.0 + 1e-9))
      << what << ": measured " << std::setprecision(10) << measured << ", the README prints " << printed.text;
}
void expectCellAsPrinted(double measured, const std::map<std::string, std::string>& row, const std::string& column,
                         const std::string& what) {
  const auto it = row.find(column);
  ASSERT_NE(it, row.end()) << what << ": the README table has no column '" << column << "'";
  const std::optional<Printed> p = leadingNumber(it->second);
  ASSERT_TRUE(p.has_value()) << what << ": '" << it->second << "' is not a number";
  expectAsPrinted(measured, *p, what);
}

/// Every number of a summary is finite (runScenario checks the top level; this looks inside objects too).
void expectFinite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number()) EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
  if (j.is_object())
    for (const auto& [k, v] : j.items()) expectFinite(v, path + "." + k);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) expectFinite(j[i], path + "[" + std::to_string(i) + "]");
}

// ------------------------------------------------------------------------------------------------ the tests
class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, RunsToAFiniteSummaryAndReproducesItsReadmeFigures) {
  const std::string file = GetParam();
  const std::string name = stemOf(file);
  figures_compared = 0;
  const Scenario sc = loadScenarioFile(file);
  EXPECT_EQ(sc.name, name) << "the default output folder is results/<name>";
  // A file of a model this build does not have yet (multibody3d, spec 12, while it is being built) loads, and is run
  // once the model is there.
  try {
    (void)makeLandingModel(sc.model);
  } catch (const InputError& e) {
    GTEST_SKIP() << name << " loads; not run: " << e.what();
  }
  const RunResult own = runScenario(sc);  // `lgsim run scenarios/<name>.yaml`: its own model and controller
  expectFinite(own.summary, name);
  EXPECT_TRUE(own.metrics.stopped) << name;
  EXPECT_GT(own.metrics.stop_distance_m, 0.0) << name;
  EXPECT_EQ(own.summary.at("model").get<std::string>(), sc.model);

  bool has_figures = false;
  // "Measured: the oracle on the reduced model".
  if (const auto it = oracleTable().find(name); it != oracleTable().end()) {
    has_figures = true;
    const auto& row = it->second;
    ASSERT_EQ(sc.model, "reduced") << "the table is of the reduced model";
    ASSERT_EQ(sc.brakes.controller.type(), "oracle") << "the table is of the oracle";
    const RunMetrics& m = own.metrics;
    expectCellAsPrinted(m.stop_distance_m, row, "oracle stop [m]", name + " oracle stop");
    expectCellAsPrinted(m.ideal_stop_distance_m, row, "limit S_ideal [m]", name + " S_ideal");
    ASSERT_TRUE(m.braking_efficiency.has_value());
    expectCellAsPrinted(*m.braking_efficiency, row, "efficiency", name + " efficiency");
    expectCellAsPrinted(m.stop_time_s, row, "stop time [s]", name + " stop time");
    expectCellAsPrinted(m.slip_in_band_fraction, row, "slip in band", name + " slip in band");
    ASSERT_TRUE(row.count("deep skids"));
    EXPECT_EQ(std::to_string(m.deep_skid_count), row.at("deep skids")) << name << " deep skids";
    ASSERT_TRUE(row.count("locked"));
    EXPECT_EQ(m.wheel_locked ? "yes" : "no", row.at("locked")) << name << " locked";
    figures_compared += 2;
  }

  // "Models agree where they should": the oracle's stop distance on each model.
  if (const auto it = modelsTable().find(name); it != modelsTable().end()) {
    has_figures = true;
    const auto& row = it->second;
    ASSERT_EQ(sc.brakes.controller.type(), "oracle") << "the table is of the oracle";
    ASSERT_TRUE(row.count("reduced [m]") && row.count("multibody [m]")) << "columns of the README table";
    std::optional<double> reduced, multibody;
    if (leadingNumber(row.at("reduced [m]"))) {
      ASSERT_EQ(sc.model, "reduced") << name << ": a reduced figure for a scenario of another model";
      reduced = own.metrics.stop_distance_m;
      expectCellAsPrinted(*reduced, row, "reduced [m]", name + " reduced");
      if (const std::optional<Printed> relaxed = bracketedNumber(row.at("reduced [m]"))) {
        const RunResult r = runScenario(loadScenarioFile(file, {"reduced_model.tire_relaxation=true"}));
        expectAsPrinted(r.metrics.stop_distance_m, *relaxed, name + " reduced with the relaxation-length tire");
      }
    }
    if (leadingNumber(row.at("multibody [m]"))) {
      if (sc.model == "multibody") {
        multibody = own.metrics.stop_distance_m;
      } else {
        const RunResult mb = runScenario(loadScenarioFile(file, {"model=multibody"}));
        EXPECT_TRUE(mb.metrics.stopped);
        expectFinite(mb.summary, name + " (multibody)");
        multibody = mb.metrics.stop_distance_m;
      }
      expectCellAsPrinted(*multibody, row, "multibody [m]", name + " multibody");
    }
    const auto diff = row.find("difference");
    if (diff != row.end() && leadingNumber(diff->second)) {
      ASSERT_TRUE(reduced && multibody) << name << ": a difference needs both models";
      expectCellAsPrinted(100.0 * (*multibody - *reduced) / *reduced, row, "difference", name + " difference [%]");
    }
  }
  if (has_figures) {
    EXPECT_GT(figures_compared, 0);
    std::cout << name << ": " << figures_compared << " README figures reproduced to the printed digit\n";
  } else {
    std::cout << name << ": the README prints no figures for it; it runs to a finite summary\n";
  }
}

TEST_P(ShippedScenario, RunsItsFirstHalfSecondOnTheThreeDModel) {
  // Issue 14: multibody3d runs every shipped scenario (`--set model=multibody3d`). The whole rolls are the README's
  // (the 3D study, validate's 3D check); here each file loads for the 3D model and its first 0.5 s (brake
  // application, or the touchdown's spin-up) run to a finite summary on the 3D model itself.
  const std::string file = GetParam();
  const Scenario sc = loadScenarioFile(file, {"model=multibody3d", "end.time_max_s=0.5"});
  const RunResult r = runScenario(sc);
  EXPECT_EQ(r.summary.at("model").get<std::string>(), "multibody3d");
  EXPECT_EQ(r.record.end_reason, EndReason::TimeLimit) << stemOf(file);
  EXPECT_NEAR(r.record.t_end_s, 0.5, 1e-6) << stemOf(file);
  expectFinite(r.summary, stemOf(file) + " (multibody3d)");
}

INSTANTIATE_TEST_SUITE_P(Files, ShippedScenario, ::testing::ValuesIn(shippedScenarioFiles()),
                         [](const auto& info) { return stemOf(info.param); });

TEST(ShippedScenarios, PrintedNumbersAreReadWithTheirLastDigit) {
  const auto a = leadingNumber("431.3 (431.0)");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->value, 431.3);
  EXPECT_DOUBLE_EQ(a->half_unit, 0.05);
  const auto b = bracketedNumber("431.3 (431.0)");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->value, 431.0);
  EXPECT_DOUBLE_EQ(b->half_unit, 0.05);
  EXPECT_FALSE(bracketedNumber("437.5 (from brake application)"));
  const auto c = leadingNumber("+1.5 %");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->value, 1.5);
  const auto d = leadingNumber("0.001");
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->half_unit, 0.0005);
  EXPECT_DOUBLE_EQ(leadingNumber("1060")->half_unit, 0.5);
  EXPECT_FALSE(leadingNumber("—"));
  EXPECT_FALSE(leadingNumber(""));
}

TEST(ShippedScenarios, TheReadmeTablesAreFoundAndNameOnlyShippedScenarios) {
  std::vector<std::string> header;
  (void)readmeTable(kOracleSection, &header);
  ASSERT_FALSE(oracleTable().empty()) << "no table under '" << kOracleSection << "' in README.md";
  ASSERT_FALSE(modelsTable().empty()) << "no table under '" << kModelsSection << "' in README.md";
  for (const char* column : {"oracle stop [m]", "limit S_ideal [m]", "efficiency", "stop time [s]", "slip in band",
                             "deep skids", "locked"})
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  std::vector<std::string> names;
  for (const std::string& f : shippedScenarioFiles()) names.push_back(stemOf(f));
  for (const Table* t : {&oracleTable(), &modelsTable()})
    for (const auto& [name, row] : *t)
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end())
          << "the README has figures for '" << name << "', which is not a file in scenarios/";
}

TEST(ShippedScenarios, PhysicalLimitsAreThoseTheReadmeStatesToThePrintedDigit) {
  // "physicalLimit reproduces the limits ... to the printed digit (dry 428.34 m / 11.357 s, ...)": from 72 m/s
  // to v_off on each file's own runway and aircraft; "mixed" is paper_mixed_runway.
  std::string text;
  for (const std::string& line : readmeSection(kOracleSection)) text += line + " ";
  static const std::regex limit(R"((dry|wet|ice|mixed) ([0-9]+\.[0-9]+) m / ([0-9]+\.[0-9]+) s)");
  int found = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), limit); it != std::sregex_iterator(); ++it) {
    const std::string which = (*it)[1].str();
    const std::string name = which == "mixed" ? "paper_mixed_runway" : which;
    const Scenario sc = loadScenarioFile((kSource / "scenarios" / (name + ".yaml")).string());
    const PhysicalLimit lim = physicalLimit(sc.setup, sc.stopSpeed(), sc.setup.initial.speed_mps);
    expectAsPrinted(lim.stop_distance_m, *leadingNumber((*it)[2].str()), name + " S_ideal [m]");
    expectAsPrinted(lim.stop_time_s, *leadingNumber((*it)[3].str()), name + " ideal stop time [s]");
    ++found;
  }
  EXPECT_EQ(found, 4) << "the README states the limits of dry, wet, ice and mixed";
}

}  // namespace
}  // namespace lgsim
