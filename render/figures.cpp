#include "render/figures.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "gear_dynamics/errors.hpp"
#include "gear_dynamics/pacejka.hpp"
#include "render/csv_table.hpp"
#include "render/plots.hpp"
#include "render/report.hpp"
#include "scenarios/run/output_folder.hpp"

namespace lgsim {

namespace fs = std::filesystem;

namespace {

// Single-quoted for the shell.
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string noQuotes(const std::string& s, const std::string& what) {
  if (s.find('\'') != std::string::npos || s.find('"') != std::string::npos)
    throw InputError(what + " '" + s + "': the renderer cannot pass a name with quotes to gnuplot");
  return s;
}

// A gnuplot assignment: name='text' or name=number.
std::string gpString(const std::string& name, const std::string& value) {
  return name + "='" + noQuotes(value, name) + "'; ";
}
std::string gpNumber(const std::string& name, double value) {
  std::ostringstream o;
  o.precision(17);
  o << name << "=" << value << "; ";
  return o.str();
}

void runGnuplot(const std::string& script, const std::string& vars) {
  const std::string gp = std::string(LGSIM_SOURCE_DIR) + "/render/" + script;
  const std::string cmd = "gnuplot -e " + shellQuote(vars) + " " + shellQuote(gp) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on render/" + script);
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

std::string namedCoefficients() {
  std::string vars;
  for (const char* name : {"dry", "wet", "ice"}) {
    PacejkaCoefficients c;
    if (!findNamedCondition(name, c)) throw std::logic_error("missing named runway condition");
    vars += gpNumber(std::string(name) + "B", c.B) + gpNumber(std::string(name) + "C", c.C) +
            gpNumber(std::string(name) + "D", c.D);
  }
  return vars;
}

// The times where the `runway` column changes, and "from>to" labels.
void runwaySwitches(const CsvTable& ts, std::string& times, std::string& labels) {
  const auto rc = ts.column("runway");
  const auto tc = ts.column("t_s");
  if (!rc || !tc) return;
  for (std::size_t i = 1; i < ts.rows.size(); ++i) {
    const auto& a = ts.rows[i - 1];
    const auto& b = ts.rows[i];
    if (*rc >= a.size() || *rc >= b.size() || a[*rc] == b[*rc]) continue;
    // Space-separated lists built by appending: g++ 12 falsely flags `" " + std::string&&` with -Wrestrict
    // (GCC PR 105329).
    if (!times.empty()) times += ' ';
    times += b[*tc];
    if (!labels.empty()) labels += ' ';
    labels += noQuotes(a[*rc] + ">" + b[*rc], "runway condition");
  }
}

std::vector<std::string> runFigures(const fs::path& dir, const fs::path& out, const std::string& fmt,
                                    const FigureOptions& o) {
  const CsvTable ts = readCsv(dir / "timeseries.csv");
  if (!fs::exists(dir / "drawing.json"))
    throw InputError(dir.string() + ": no drawing.json (written by an older lgsim: run it again)");
  const double r_main = readJson(dir / "drawing.json").at("wheel_radius_main_m").get<double>();
  std::string times, labels;
  runwaySwitches(ts, times, labels);
  const bool has_mb = ts.column("strut_stroke_main_m").has_value() && ts.column("pitch_deg").has_value();
  std::string vars = gpString("dir", fs::absolute(dir).string()) + gpString("out", out.string()) +
                     gpString("fmt", fmt) + gpString("dir_gp", std::string(LGSIM_SOURCE_DIR) + "/render") +
                     gpNumber("r_main", r_main) + gpString("switches", times) + gpString("switch_labels", labels) +
                     gpNumber("has_mb", has_mb ? 1 : 0) + namedCoefficients();
  if (!o.table_dir.empty() && fmt == "svg") vars += gpString("tabledir", fs::absolute(o.table_dir).string());
  runGnuplot("figures_run.gp", vars);
  std::vector<std::string> names = {"mu_slip", "speeds", "slip", "brake_torque", "gear_loads"};
  if (has_mb) names.push_back("struts_pitch");
  return names;
}

}  // namespace

OutputKind outputKind(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such folder");
  if (fs::exists(dir / "timeseries.csv")) return OutputKind::Run;
  if (fs::exists(dir / "compare.csv")) return OutputKind::Compare;
  if (fs::exists(dir / "convergence.csv") || fs::exists(dir / "algorithm_comparison.csv")) return OutputKind::Tune;
  throw InputError(dir.string() +
                   ": not an lgsim output folder (no timeseries.csv, compare.csv, convergence.csv or "
                   "algorithm_comparison.csv; run `lgsim run`, `compare` or `tune` first)");
}

std::vector<CompareGroup> compareGroups(const fs::path& dir) {
  const CsvTable t = readCsv(dir / "compare.csv");
  const auto sc = t.column("scenario");
  const auto ct = t.column("controller");
  if (!sc || !ct) throw InputError((dir / "compare.csv").string() + ": no scenario and controller columns");
  std::vector<CompareGroup> groups;
  for (const auto& row : t.rows) {
    const std::string& s = row.at(*sc);
    const std::string& c = row.at(*ct);
    CompareGroup* g = nullptr;
    for (auto& x : groups)
      if (x.scenario == s) g = &x;
    if (!g) g = &groups.emplace_back(CompareGroup{s, {}, {}});
    const std::string folder = compareRunFolderName(s, c);
    if (!fs::exists(dir / folder / "timeseries.csv")) continue;  // written by an lgsim without the runs' folders
    g->controllers.push_back(c);
    g->folders.push_back(folder);
  }
  return groups;
}

std::vector<std::string> drawFigures(const fs::path& dir, const FigureOptions& o) {
  const OutputKind kind = outputKind(dir);
  noQuotes(fs::absolute(dir).string(), "folder");
  // Drawn into a hidden folder beside the results and moved in when gnuplot has succeeded for every figure.
  const fs::path tmp = dir / (".figures-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directory(tmp);
  const std::string out = fs::absolute(tmp).string();
  std::vector<std::string> names;
  try {
    for (const std::string fmt : {"png", "svg"}) {
      names.clear();
      if (kind == OutputKind::Run) {
        names = runFigures(dir, out, fmt, o);
      } else if (kind == OutputKind::Compare) {
        for (const CompareGroup& g : compareGroups(dir)) {
          if (g.folders.empty()) continue;
          std::string runs, labels;
          for (std::size_t i = 0; i < g.folders.size(); ++i) {
            if (i > 0) {  // appended, not `" " + ...`: see runwaySwitches
              runs += ' ';
              labels += ' ';
            }
            runs += g.folders[i];
            labels += noQuotes(g.controllers[i], "controller");
          }
          const std::string scen = fileSafeName(g.scenario);
          runGnuplot("figures_compare.gp", gpString("dir", fs::absolute(dir).string()) + gpString("out", out) +
                                               gpString("fmt", fmt) +
                                               gpString("dir_gp", std::string(LGSIM_SOURCE_DIR) + "/render") +
                                               gpString("scenario", scen) + gpString("runs", runs) +
                                               gpString("labels", labels));
          for (const char* f : {"_speed", "_slip", "_brake_torque"}) names.push_back("compare_" + scen + f);
        }
      } else {
        const bool conv = fs::exists(dir / "convergence.csv");
        const bool cmp = fs::exists(dir / "algorithm_comparison.csv");
        runGnuplot("figures_tune.gp", gpString("dir", fs::absolute(dir).string()) + gpString("out", out) +
                                          gpString("fmt", fmt) +
                                          gpString("dir_gp", std::string(LGSIM_SOURCE_DIR) + "/render") +
                                          gpNumber("has_convergence", conv) + gpNumber("has_comparison", cmp));
        if (conv) names.push_back("convergence");
        if (cmp) names.push_back("algorithms");
      }
    }
    for (const auto& n : names)
      for (const char* ext : {".png", ".svg"}) {
        if (!fs::exists(tmp / (n + ext))) throw std::runtime_error("gnuplot did not write " + n + ext);
        fs::rename(tmp / (n + ext), dir / (n + ext));
      }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  fs::remove_all(tmp, ec);
  return names;
}

fs::path renderFolder(const fs::path& dir, const FigureOptions& o) {
  const OutputKind kind = outputKind(dir);
  if (kind == OutputKind::Run) drawRunPlots(dir);
  const std::vector<std::string> figures = drawFigures(dir, o);
  return writeReport(dir, kind, figures);
}

}  // namespace lgsim
