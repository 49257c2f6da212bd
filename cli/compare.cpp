#include "cli/compare.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/progress.hpp"
#include "controller/controller_config.hpp"
#include "render/figures.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/full_precision.hpp"
#include "scenarios/run/run_output.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "gear_dynamics/errors.hpp"

namespace lgsim::cli {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

struct Row {
  std::string scenario, controller;
  RunMetrics m;
  std::string error;  ///< the run failed (numerical trouble, a broken invariant): its message; the metrics are empty
  std::optional<double> over_oracle;  ///< braking efficiency / the oracle's on the same scenario (spec 8), when run
};

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

std::vector<std::string> cells(const Row& r) {
  const RunMetrics& m = r.m;
  if (!r.error.empty()) return {r.scenario, r.controller, "failed (see compare.csv)", "-", "-", "-", "-", "-", "-", "-"};
  return {r.scenario,
          r.controller,
          fixed(m.stop_distance_m, 1) + (m.stopped ? "" : " (not stopped)"),
          m.braking_efficiency ? fixed(*m.braking_efficiency, 3) : "n/a",
          r.over_oracle ? fixed(*r.over_oracle, 3) : "-",
          fixed(m.slip_in_band_fraction, 3),
          std::to_string(m.deep_skid_count),
          m.wheel_locked ? "yes" : "no",
          fixed(m.itae, 2),
          fixed(m.peak_slip, 3)};
}

const std::vector<std::string> kHeader = {"scenario",     "controller", "stop distance [m]", "braking efficiency",
                                          "of oracle",    "slip in band", "deep skids", "wheel lock",
                                          "ITAE [s^2]",   "peak slip"};

/// compare.csv is for programs: snake_case names with the unit suffix, full precision, one quantity per column,
/// flags as true/false, an empty cell where a value does not exist (efficiency of a run that did not stop).
const std::vector<std::string> kCsvHeader = {"scenario",        "controller",     "stopped",
                                             "stop_distance_m", "stop_time_s",    "braking_efficiency",
                                             "slip_in_band_fraction", "deep_skid_count", "deep_skid_longest_s",
                                             "wheel_locked",    "itae_s2",        "iae_s",
                                             "peak_slip",       "nose_load_peak_N", "main_load_peak_N",
                                             "efficiency_over_oracle", "wheel_lock_longest_s", "error"};

std::string full(double v) { return fullPrecision(v); }

std::vector<std::string> csvCells(const Row& r) {
  const RunMetrics& m = r.m;
  if (!r.error.empty()) {
    std::vector<std::string> c(kCsvHeader.size());
    c.front() = r.scenario;
    c[1] = r.controller;
    c.back() = r.error;
    return c;
  }
  return {r.scenario,
          r.controller,
          m.stopped ? "true" : "false",
          full(m.stop_distance_m),
          full(m.stop_time_s),
          m.braking_efficiency ? full(*m.braking_efficiency) : "",
          full(m.slip_in_band_fraction),
          std::to_string(m.deep_skid_count),
          full(m.deep_skid_longest_s),
          m.wheel_locked ? "true" : "false",
          full(m.itae),
          full(m.iae),
          full(m.peak_slip),
          full(m.nose_load_peak_N),
          full(m.main_load_peak_N),
          r.over_oracle ? full(*r.over_oracle) : "",
          full(m.wheel_lock_longest_s),
          ""};
}

/// A CSV field: quoted when it holds a comma or a quote (scenario names are plain, but a file name need not be).
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

int commandCompare(const CompareOptions& o) {
  const std::vector<std::string> controllers = splitList(o.controllers);
  if (controllers.empty() && o.controller_files.empty())
    throw InputError("--controllers: give at least one controller type (or --controller-file)");
  const auto& known = controllerTypes();
  for (const auto& c : controllers) {
    if (std::find(known.begin(), known.end(), c) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : "|") + k;
      throw InputError("--controllers: unknown controller type '" + c + "' (one of " + list + ")");
    }
  }
  // Load (and so check) every scenario with every controller before running anything.
  std::vector<Scenario> runs;
  std::vector<std::string> labels;
  // A controller file's column is named after the file (its stem); its keys go before --set, as in lgsim run.
  // Labels are unique (they name the run folders and the figures' groups): a stem that is a type in the list, or
  // another file's stem, gets _2, _3, ...; so a file named oracle.yaml never becomes the oracle reference.
  std::vector<std::pair<std::string, std::vector<std::string>>> files;
  std::vector<std::string> taken = controllers;
  for (const auto& f : o.controller_files) {
    const std::string stem = std::filesystem::path(f).stem().string();
    std::string label = stem;
    for (int k = 2; std::find(taken.begin(), taken.end(), label) != taken.end(); ++k) label = stem + "_" + std::to_string(k);
    taken.push_back(label);
    files.emplace_back(label, controllerFileOverrides(f));
  }
  for (const auto& file : o.scenarios) {
    for (const auto& c : controllers) {
      std::vector<std::string> overrides = o.overrides;
      overrides.push_back("controller.type=" + c);
      if (!o.model.empty()) overrides.push_back("model=" + o.model);
      runs.push_back(loadScenarioFile(file, overrides));
      labels.push_back(c);
    }
    for (const auto& [label, keys] : files) {
      std::vector<std::string> overrides = keys;
      overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
      if (!o.model.empty()) overrides.push_back("model=" + o.model);
      runs.push_back(loadScenarioFile(file, overrides));
      labels.push_back(label);
    }
  }
  OutputFolder folder(o.out_dir);  // checked before the runs; replaced whole when they have all succeeded
  std::vector<Row> rows;
  int failed = 0;
  ProgressLine line("run", runs.size(), ProgressLine::wanted(o.progress));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    line.update(i, runs[i].name + " with " + labels[i]);
    std::filesystem::path sub = folder.staging() / compareRunFolderName(runs[i].name, labels[i]);
    for (int k = 2; std::filesystem::exists(sub); ++k)  // the same scenario given twice
      sub = folder.staging() / (compareRunFolderName(runs[i].name, labels[i]) + "_" + std::to_string(k));
    std::filesystem::create_directory(sub);
    RunResult r;
    try {
      r = runScenarioInto(runs[i], sub);  // the time series streams into the run's sub-folder
    } catch (const SimulationError& e) {
      // One run's numerical trouble is that run's result, reported in its row; the others still count. Its
      // sub-folder goes: nothing that looks like a result is left of it.
      std::filesystem::remove_all(sub);
      if (ProgressLine::wanted(o.progress)) std::cerr << "\n";  // below the progress line
      std::cerr << "lgsim: run failed: " << runs[i].name << " with " << labels[i] << ": " << e.what() << "\n";
      rows.push_back({runs[i].name, labels[i], RunMetrics{}, e.what(), std::nullopt});
      ++failed;
      continue;
    }
    rows.push_back({runs[i].name, labels[i], r.metrics, "", std::nullopt});  // over_oracle: set below
  }
  line.update(runs.size());
  // Spec 8: where the oracle ran on the same scenario file and model, each run's efficiency over the oracle's.
  const std::size_t per_scenario = runs.size() / std::max<std::size_t>(o.scenarios.size(), 1);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t first = i - i % per_scenario;
    for (std::size_t k = first; k < first + per_scenario; ++k) {
      if (labels[k] != "oracle" || !rows[k].error.empty() || !rows[k].m.braking_efficiency) continue;
      if (rows[i].error.empty() && rows[i].m.braking_efficiency && *rows[k].m.braking_efficiency > 0.0)
        rows[i].over_oracle = *rows[i].m.braking_efficiency / *rows[k].m.braking_efficiency;
      break;
    }
  }

  std::ostringstream csv, md;
  for (std::size_t j = 0; j < kCsvHeader.size(); ++j) csv << (j ? "," : "") << kCsvHeader[j];
  csv << "\n";
  md << "|";
  for (const auto& h : kHeader) md << " " << h << " |";
  md << "\n|";
  for (std::size_t j = 0; j < kHeader.size(); ++j) md << (j < 2 ? "---|" : "---:|");
  md << "\n";
  std::vector<std::size_t> width(kHeader.size());
  for (std::size_t j = 0; j < kHeader.size(); ++j) width[j] = kHeader[j].size();
  std::vector<std::vector<std::string>> table;
  for (const Row& r : rows) {
    auto c = cells(r);
    for (std::size_t j = 0; j < c.size(); ++j) width[j] = std::max(width[j], c[j].size());
    const auto machine = csvCells(r);
    for (std::size_t j = 0; j < machine.size(); ++j) csv << (j ? "," : "") << csvField(machine[j]);
    csv << "\n";
    md << "|";
    for (const auto& s : c) md << " " << s << " |";
    md << "\n";
    table.push_back(std::move(c));
  }
  writeFileAtomically(folder.staging() / "compare.csv", csv.str());
  writeFileAtomically(folder.staging() / "compare.md", md.str());
  if (o.plot) renderFolder(folder.staging());
  folder.commit();
  const std::filesystem::path& out = folder.target();

  auto printRow = [&](const std::vector<std::string>& c) {
    for (std::size_t j = 0; j < c.size(); ++j)
      std::cout << (j < 2 ? std::left : std::right) << std::setw(static_cast<int>(width[j])) << c[j] << "  ";
    std::cout << "\n";
  };
  printRow(kHeader);
  for (const auto& c : table) printRow(c);
  std::cout << std::left << "results: " << (out / "compare.csv").string() << ", " << (out / "compare.md").string()
            << ", " << (out / "<scenario>__<controller>").string() << "/\n";
  if (o.plot) std::cout << "report: " << (out / "report.html").string() << "\n";
  if (failed > 0) {
    std::cerr << "lgsim: " << failed << " of " << rows.size() << " runs failed (their rows say why); exit code 1\n";
    return 1;
  }
  return 0;
}

}  // namespace lgsim::cli
