#include "render/report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gear_dynamics/errors.hpp"
#include "render/csv_table.hpp"
#include "scenarios/run/run_output.hpp"

namespace lgsim {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxRowsPerRun = 6000;  // longer runs are thinned (every k-th row) in the page

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json readJsonFile(const fs::path& file) {
  try {
    return nlohmann::json::parse(readText(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// Six significant digits: the page's numbers stay short and plotting needs no more.
double short6(double v) {
  if (!std::isfinite(v)) return v;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::stod(buf);
}

nlohmann::json numberColumn(const std::vector<double>& v, std::size_t stride) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < v.size(); i += stride) {
    if (std::isfinite(v[i])) a.push_back(short6(v[i]));
    else a.push_back(nullptr);
  }
  return a;
}

// One run folder as the page's data: its summary and every column of its time series (the `runway` column
// as text), plus the braked wheel's turned angle, the integral of wheel_omega_radps (trapezoids), computed
// before any thinning.
nlohmann::json runData(const fs::path& dir, const std::string& label) {
  const CsvTable ts = readCsv(dir / "timeseries.csv");
  nlohmann::json run;
  run["label"] = label;
  run["summary"] = readJsonFile(dir / "summary.json");
  run["drawing"] = readJsonFile(dir / "drawing.json");
  const std::size_t n = ts.rows.size();
  const std::size_t stride = n > kMaxRowsPerRun ? (n + kMaxRowsPerRun - 1) / kMaxRowsPerRun : 1;
  run["stride"] = stride;
  nlohmann::json cols = nlohmann::json::object();
  for (const auto& name : ts.header) {
    if (name == "runway") {
      const std::size_t c = *ts.column(name);
      nlohmann::json a = nlohmann::json::array();
      for (std::size_t i = 0; i < n; i += stride) a.push_back(c < ts.rows[i].size() ? ts.rows[i][c] : "");
      cols[name] = a;
    } else {
      cols[name] = numberColumn(ts.numbers(name), stride);
    }
  }
  if (ts.column("wheel_omega_radps") && ts.column("t_s")) {
    const auto t = ts.numbers("t_s");
    const auto w = ts.numbers("wheel_omega_radps");
    std::vector<double> angle(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) angle[i] = angle[i - 1] + 0.5 * (w[i] + w[i - 1]) * (t[i] - t[i - 1]);
    cols["wheel_angle_rad"] = numberColumn(angle, stride);
  }
  run["cols"] = cols;
  return run;
}

nlohmann::json csvData(const fs::path& file) {
  const CsvTable t = readCsv(file);
  return {{"header", t.header}, {"rows", t.rows}};
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// The figure's SVG without its XML prolog, for inlining.
std::string inlineSvg(const fs::path& file) {
  const std::string svg = readText(file);
  const auto at = svg.find("<svg");
  if (at == std::string::npos) throw std::runtime_error(file.string() + ": not an SVG file");
  return svg.substr(at);
}

void replaceOnce(std::string& text, const std::string& marker, const std::string& with) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("report template: no marker " + marker);
  text.replace(at, marker.size(), with);
}

}  // namespace

fs::path writeReport(const fs::path& dir, OutputKind kind, const std::vector<std::string>& figures) {
  const fs::path web = fs::path(LGSIM_SOURCE_DIR) / "render" / "web";
  const fs::path vendor = fs::path(LGSIM_WEB_VENDOR_DIR);
  nlohmann::json data;
  std::string title;
  data["runs"] = nlohmann::json::array();
  if (kind == OutputKind::Run) {
    data["kind"] = "run";
    nlohmann::json run = runData(dir, "");
    const auto& s = run["summary"];
    title = "lgsim run: " + s.value("scenario", std::string("?")) + ", " + s.value("controller", std::string("?")) +
            ", " + s.value("model", std::string("?")) + " model";
    data["runs"].push_back(std::move(run));
  } else if (kind == OutputKind::Compare) {
    data["kind"] = "compare";
    data["table"] = csvData(dir / "compare.csv");
    nlohmann::json groups = nlohmann::json::array();
    for (const CompareGroup& g : compareGroups(dir)) {
      nlohmann::json idx = nlohmann::json::array();
      for (std::size_t i = 0; i < g.folders.size(); ++i) {
        idx.push_back(data["runs"].size());
        data["runs"].push_back(runData(dir / g.folders[i], g.controllers[i]));
      }
      groups.push_back({{"scenario", g.scenario}, {"runs", idx}});
    }
    data["groups"] = groups;
    title = "lgsim compare: " + std::to_string(groups.size()) + " scenario(s), controllers overlaid";
  } else {
    data["kind"] = "tune";
    if (fs::exists(dir / "summary.json")) data["summary"] = readJsonFile(dir / "summary.json");
    if (fs::exists(dir / "convergence.csv")) data["convergence"] = csvData(dir / "convergence.csv");
    if (fs::exists(dir / "algorithm_comparison.csv")) data["algorithms"] = csvData(dir / "algorithm_comparison.csv");
    title = fs::exists(dir / "algorithm_comparison.csv") ? "lgsim tune: PSO algorithm comparison" : "lgsim tune: ADRC tuning";
  }
  data["title"] = title;

  std::string figs;
  for (const auto& name : figures) {
    figs += "<figure class=\"fig\" id=\"fig-" + htmlEscape(name) + "\">" + inlineSvg(dir / (name + ".svg")) +
            "<figcaption>" + htmlEscape(name) + ".svg / " + htmlEscape(name) + ".png</figcaption></figure>\n";
  }

  std::string uplot_js, uplot_css;
  if (fs::exists(vendor / "uPlot.iife.min.js") && fs::exists(vendor / "uPlot.min.css")) {
    uplot_js = readText(vendor / "uPlot.iife.min.js");
    uplot_css = readText(vendor / "uPlot.min.css");
  } else {
    std::cerr << "lgsim: report: the chart library (uPlot) was not installed at build time (" << vendor.string()
              << "); the report has no zoomable plots (run scripts/install_deps.sh and rebuild)\n";
  }
  std::string json = data.dump();
  // Inside <script>: a "</" in a string must not close the element.
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");

  std::string page = readText(web / "report.html");
  replaceOnce(page, "{{TITLE}}", htmlEscape(title));
  replaceOnce(page, "/*{{UPLOT_CSS}}*/", uplot_css);
  replaceOnce(page, "/*{{REPORT_CSS}}*/", readText(web / "report.css"));
  replaceOnce(page, "{{HEADING}}", htmlEscape(title));
  replaceOnce(page, "{{FIGURES}}", figs);
  replaceOnce(page, "{{DATA}}", json);
  replaceOnce(page, "/*{{UPLOT_JS}}*/", uplot_js);
  replaceOnce(page, "/*{{REPORT_JS}}*/", readText(web / "report.js"));
  const fs::path out = dir / "report.html";
  writeFileAtomically(out, page);
  return out;
}

}  // namespace lgsim
