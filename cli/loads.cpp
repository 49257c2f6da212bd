#include "cli/loads.hpp"

#include "cli/progress.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/loads.hpp"
#include "scenarios/run/output_folder.hpp"
#include "scenarios/run/run_output.hpp"

namespace lgsim::cli {
namespace {

const char* const kLoadsHelp = R"(
Runs the scenario on the multibody model and writes DIR/loads.csv (nose and main vertical loads against time beside
the quasi-static loads of Eqs. 2-3 at the same instant's deceleration, at the nominal geometry and at the instant's
attitude, and the static split) and DIR/loads_summary.json (peak nose load, its ratio to static, the dynamic
factor, the time of the peak, the main gear's minimum load, the pitch mode's damping ratio identified from a sudden
brake application, and the nose reaction of 14 CFR 25.493(e) with it and with f = 2).
--vary KEY=v1,v2,... (repeatable; the points are every combination): DIR/point_<k>/ for each point and
DIR/loads_vary.csv, DIR/loads_vary.md, one row per point. Values are YAML as for --set (no commas inside one).
Exit codes: 0 success, 2 bad input, 1 a run failed.)";

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

Axis parseAxis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= text.size())
    throw InputError("--vary " + text + ": expected KEY=v1,v2,...");
  Axis a;
  a.key = text.substr(0, eq);
  std::string list = text.substr(eq + 1);
  if (list.size() >= 2 && list.front() == '[' && list.back() == ']') list = list.substr(1, list.size() - 2);
  std::stringstream ss(list);
  for (std::string v; std::getline(ss, v, ',');) {
    v.erase(0, v.find_first_not_of(" \t"));
    v.erase(v.find_last_not_of(" \t") + 1);
    if (v.empty()) throw InputError("--vary " + text + ": an empty value");
    a.values.push_back(v);
  }
  return a;
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

void writeStudy(const LoadsStudy& s, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  writeFileAtomically(dir / "loads.csv", loadsCsv(s.rows));
  writeFileAtomically(dir / "loads_summary.json", loadsSummaryJson(s.summary));
}

void printSummary(const LoadsSummary& s) {
  std::cout << "  peak nose load              " << fixed(s.nose_load_peak_N / 1e3, 2) << " kN at "
            << fixed(s.nose_load_peak_time_s, 2) << " s (" << fixed(s.nose_load_peak_ratio_static, 3)
            << " x static)\n"
            << "  dynamic factor              " << fixed(s.dynamic_factor, 3) << " (Eq. 3 at the peak "
            << fixed(s.nose_eq3_at_peak_N / 1e3, 2) << " kN; at the instant's deceleration "
            << fixed(s.dynamic_factor_deceleration, 3) << ", " << fixed(s.nose_quasi_static_at_peak_N / 1e3, 2)
            << " kN)\n"
            << "  main gear minimum load      " << fixed(s.main_load_min_N / 1e3, 2) << " kN per wheel\n"
            << "  pitch damping ratio         " << (s.pitch.identified ? fixed(s.pitch.zeta, 3) : "not identified")
            << ", period " << fixed(s.pitch.period_s, 2) << " s; f formula " << fixed(s.pitch.f_formula, 3)
            << ", simulated " << fixed(s.pitch.f_simulated, 3) << " (pitch), " << fixed(s.pitch.f_nose_simulated, 3)
            << " (nose load)\n"
            << "  14 CFR 25.493(e) V_N        " << fixed(s.far25_493_nose_load_N / 1e3, 2) << " kN (f = 2: "
            << fixed(s.far25_493_nose_load_f2_N / 1e3, 2) << " kN)\n";
}

}  // namespace

CLI::App* addLoadsCommand(CLI::App& app, LoadsOptions& o) {
  CLI::App* c = app.add_subcommand("loads", "nose and main gear loads of the multibody model against Eqs. 2-3 and 14 CFR 25.493");
  c->footer(kLoadsHelp);
  c->add_option("scenario", o.scenario, "scenario file")->required();
  c->add_option("--vary", o.vary, "KEY=v1,v2,...: one study per value (repeatable: every combination)")
      ->take_all()
      ->allow_extra_args(false);
  c->add_option("--set", o.overrides, "override a key: key.path=value (repeatable)")->take_all()->allow_extra_args(false);
  c->add_option("--out", o.out_dir, "output folder")->required();
  c->add_flag("--progress", o.progress, "with --vary: show the progress line also when stderr is not a terminal");
  return c;
}

int runLoadsCommand(const LoadsOptions& o) {
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parseAxis(v));
  // Every point's overrides: the product of the axes, the first axis slowest.
  std::vector<std::vector<std::string>> points = {{}};
  for (const Axis& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& p : points)
      for (const auto& v : a.values) {
        auto q = p;
        q.push_back(a.key + "=" + v);
        next.push_back(q);
      }
    points = next;
  }
  // Load (and so check) every point before anything runs; the multibody model whatever the file says.
  std::vector<Scenario> scenarios;
  for (const auto& p : points) {
    std::vector<std::string> overrides = o.overrides;
    overrides.insert(overrides.end(), p.begin(), p.end());
    overrides.push_back("model=multibody");
    scenarios.push_back(loadScenarioFile(o.scenario, overrides));
  }
  OutputFolder folder(o.out_dir);
  if (axes.empty()) {
    const LoadsStudy s = runLoadsStudy(scenarios.front());
    writeStudy(s, folder.staging());
    folder.commit();
    std::cout << scenarios.front().name << " (multibody)\n";
    printSummary(s.summary);
    std::cout << "results: " << (folder.target() / "loads.csv").string() << ", "
              << (folder.target() / "loads_summary.json").string() << "\n";
    return 0;
  }
  std::ostringstream csv, md;
  for (const Axis& a : axes) csv << a.key << ",";
  for (std::size_t j = 0; j < loadsSummaryColumns().size(); ++j) csv << (j ? "," : "") << loadsSummaryColumns()[j];
  csv << "\n";
  md << "|";
  for (const Axis& a : axes) md << " " << a.key << " |";
  md << " peak nose load [kN] | peak / static | dynamic factor | time of peak [s] | main min [kN] | zeta | "
        "f (zeta) | f pitch | f nose | 25.493 V_N [kN] |\n|";
  for (std::size_t j = 0; j < axes.size() + 10; ++j) md << "---:|";
  md << "\n";
  // Each point's summary is a result: it goes to stdout as it comes; the progress line (stderr) sits below it.
  ProgressLine line("point", scenarios.size(), ProgressLine::wanted(o.progress));
  line.update(0);
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const LoadsStudy s = runLoadsStudy(scenarios[k]);
    line.clear();
    writeStudy(s, folder.staging() / ("point_" + std::to_string(k)));
    std::vector<std::string> values;
    for (const auto& ov : points[k]) values.push_back(ov.substr(ov.find('=') + 1));
    for (const auto& v : values) csv << v << ",";
    const auto cells = loadsSummaryCells(s.summary);
    for (std::size_t j = 0; j < cells.size(); ++j) csv << (j ? "," : "") << cells[j];
    csv << "\n";
    const LoadsSummary& m = s.summary;
    md << "|";
    for (const auto& v : values) md << " " << v << " |";
    md << " " << fixed(m.nose_load_peak_N / 1e3, 1) << " | " << fixed(m.nose_load_peak_ratio_static, 2) << " | "
       << fixed(m.dynamic_factor, 3) << " | " << fixed(m.nose_load_peak_time_s, 2) << " | "
       << fixed(m.main_load_min_N / 1e3, 1) << " | " << fixed(m.pitch.zeta, 3) << " | " << fixed(m.pitch.f_formula, 3)
       << " | " << fixed(m.pitch.f_simulated, 3) << " | " << fixed(m.pitch.f_nose_simulated, 3) << " | "
       << fixed(m.far25_493_nose_load_N / 1e3, 1) << " |\n";
    std::cout << "point " << k << ":";
    for (const auto& ov : points[k]) std::cout << " " << ov;
    std::cout << "\n";
    printSummary(m);
    std::cout << std::flush;
    line.update(k + 1);
  }
  writeFileAtomically(folder.staging() / "loads_vary.csv", csv.str());
  writeFileAtomically(folder.staging() / "loads_vary.md", md.str());
  folder.commit();
  std::cout << md.str() << "results: " << (folder.target() / "loads_vary.csv").string() << ", "
            << (folder.target() / "loads_vary.md").string() << ", " << (folder.target() / "point_<k>").string()
            << "/\n";
  return 0;
}

}  // namespace lgsim::cli
