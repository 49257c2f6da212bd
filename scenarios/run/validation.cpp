#include "scenarios/run/validation.hpp"
#include "scenarios/run/full_precision.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"

namespace lgsim {
namespace {

std::string full(double v) { return fullPrecision(v); }
std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::size_t column(const RunRecord& rec, const std::string& name) {
  const auto it = std::find(rec.extra_columns.begin(), rec.extra_columns.end(), name);
  if (it == rec.extra_columns.end()) throw std::invalid_argument("the record has no column " + name);
  return static_cast<std::size_t>(it - rec.extra_columns.begin());
}

/// The reduced record's row quantity at time t (linear interpolation; the rows are in time order).
double interpolate(const RunRecord& rec, double t, double (*quantity)(const OutputRow&)) {
  const auto& rows = rec.rows;
  const auto it = std::lower_bound(rows.begin(), rows.end(), t, [](const OutputRow& r, double x) { return r.t_s < x; });
  if (it == rows.begin()) return quantity(rows.front());
  if (it == rows.end()) return quantity(rows.back());
  const OutputRow& b = *it;
  const OutputRow& a = *(it - 1);
  const double f = b.t_s > a.t_s ? (t - a.t_s) / (b.t_s - a.t_s) : 1.0;
  return quantity(a) + f * (quantity(b) - quantity(a));
}

double speedOf(const OutputRow& r) { return r.v_mps; }
double slipOf(const OutputRow& r) { return r.slip; }

/// Whether `m` lies between a and b (inclusive), or is nearer b than a.
bool closes(double m, double a, double b) {
  return (m >= std::min(a, b) && m <= std::max(a, b)) || std::abs(m - b) <= std::abs(m - a);
}

}  // namespace

const std::vector<ValidationComparison>& validationComparisons() {
  static const std::vector<ValidationComparison> list = {
      {"stop_distance_m", "stop_distance", true, ""},
      {"stop_time_s", "stop_time", true, ""},
      {"speed_rms_difference_mps", "speed_rms", false, "mps"},
      {"main_load_mean_N", "main_load_mean", true, ""},
      {"main_load_peak_N", "main_load_peak", true, ""},
      {"nose_load_mean_N", "nose_load_mean", true, ""},
      {"nose_load_peak_N", "nose_load_peak", true, ""},
      {"slip_rms_difference", "slip_rms", false, ""},
      // The multibody stop distance against the reduced model re-run with the measured attitude: passes when
      // within the tolerance or between the nominal and the re-run reduced model (the geometry brackets it).
      {"stop_distance_bracketed_m", "bracketing", true, ""},
  };
  return list;
}

bool ValidationCase::passed() const {
  if (!error.empty()) return false;
  return std::all_of(rows.begin(), rows.end(), [](const ValidationRow& r) { return r.pass; });
}

BrakingAttitude measureBrakingAttitude(const Scenario& multibody, const RunRecord& rec) {
  BrakingAttitude a;
  if (rec.rows.empty()) return a;
  const std::size_t i_pitch = column(rec, "pitch_deg"), i_height = column(rec, "cg_height_m");
  const std::string start_condition = rec.rows.front().runway;
  const double v_min = multibody.stopSpeed();
  double pitch = 0.0, height = 0.0, load = 0.0;
  for (const OutputRow& row : rec.rows) {
    if (row.t_s < rec.t_brake_s + 1.0 || row.runway != start_condition || row.v_mps <= v_min) continue;
    pitch += row.extra[i_pitch];
    height += row.extra[i_height];
    load += row.Fz_main_N;
    ++a.rows;
  }
  if (a.rows == 0) return a;
  a.pitch_down_rad = -pitch / a.rows * M_PI / 180.0;
  a.cg_height_m = height / a.rows;
  // The tire's radial law is linear in the deflection (gear_dynamics/tire_radial.hpp); its damping averages out.
  const TireParams& tire = multibody.setup.aircraft.mainTire();
  a.loaded_radius_m = tire.free_radius_m - load / a.rows / tire.stiffness_Npm;
  return a;
}

Scenario withMeasuredAttitude(Scenario reduced, const BrakingAttitude& a) {
  if (a.rows == 0) return reduced;
  GeometryParams& g = reduced.setup.aircraft.geometry;
  g.main_gear_aft_m += a.cg_height_m * a.pitch_down_rad;
  g.nose_gear_ahead_m -= a.cg_height_m * a.pitch_down_rad;
  g.cg_height_m = a.cg_height_m;
  reduced.setup.aircraft.gear.main.wheel.rolling_radius_m = a.loaded_radius_m;  // the plant's r; the controllers keep theirs
  return reduced;
}

double rowRmsDifference(const RunRecord& m, const RunRecord& r, double v_min, double (*quantity)(const OutputRow&)) {
  if (m.rows.empty() || r.rows.empty()) return 0.0;
  const double t_end = std::min(m.rows.back().t_s, r.rows.back().t_s);
  double sum = 0.0;
  long n = 0;
  for (const OutputRow& row : m.rows) {
    if (row.t_s > t_end) break;
    if (row.v_mps <= v_min || interpolate(r, row.t_s, speedOf) <= v_min) continue;
    const double d = quantity(row) - interpolate(r, row.t_s, quantity);
    sum += d * d;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

ValidationCase compareValidationRuns(const Scenario& reduced, const RunResult& r, const Scenario& multibody,
                                     const RunResult& m, const RunResult& ra, const BrakingAttitude& attitude,
                                     const ValidationTolerances& tolerances) {
  ValidationCase c;
  c.scenario = multibody.name;
  c.attitude = attitude;
  const double v_min = std::max(reduced.stopSpeed(), multibody.stopSpeed());
  auto value = [](const std::string& name, const RunMetrics& x) {
    if (name == "stop_distance_m" || name == "stop_distance_bracketed_m") return x.stop_distance_m;
    if (name == "stop_time_s") return x.stop_time_s;
    if (name == "main_load_mean_N") return x.main_load_mean_N;
    if (name == "main_load_peak_N") return x.main_load_peak_N;
    if (name == "nose_load_mean_N") return x.nose_load_mean_N;
    if (name == "nose_load_peak_N") return x.nose_load_peak_N;
    throw std::logic_error("no metric for comparison " + name);
  };
  for (const ValidationComparison& k : validationComparisons()) {
    const auto tol = tolerances.find(k.key);
    if (tol == tolerances.end()) throw std::logic_error("no tolerance for " + k.key);
    ValidationRow row;
    row.comparison = k.name;
    row.tolerance = tol->second.value;
    row.reason = tol->second.reason;
    if (!k.relative) {
      double (*q)(const OutputRow&) = k.key == "speed_rms" ? speedOf : slipOf;
      row.multibody = rowRmsDifference(m.record, r.record, v_min, q);
      row.difference = row.multibody;
      row.difference_attitude = rowRmsDifference(m.record, ra.record, v_min, q);
      row.reduced_attitude = 0.0;
      row.gap_closed = row.difference_attitude <= row.difference;
      row.pass = row.difference <= row.tolerance;
    } else if (k.key == "bracketing") {
      const double s_nominal = r.metrics.stop_distance_m;
      row.reduced = ra.metrics.stop_distance_m;
      row.multibody = m.metrics.stop_distance_m;
      row.difference = (row.multibody - row.reduced) / row.reduced;
      row.reduced_attitude = row.reduced;
      row.difference_attitude = row.difference;
      row.gap_closed = closes(row.multibody, s_nominal, row.reduced);
      const bool between = row.multibody >= std::min(s_nominal, row.reduced) &&
                           row.multibody <= std::max(s_nominal, row.reduced);
      row.pass = between || std::abs(row.difference) <= row.tolerance;
    } else {
      row.reduced = value(k.name, r.metrics);
      row.multibody = value(k.name, m.metrics);
      row.difference = (row.multibody - row.reduced) / row.reduced;
      row.reduced_attitude = value(k.name, ra.metrics);
      row.difference_attitude = (row.multibody - row.reduced_attitude) / row.reduced_attitude;
      row.gap_closed = closes(row.multibody, row.reduced, row.reduced_attitude);
      row.pass = std::abs(row.difference) <= row.tolerance;
    }
    c.rows.push_back(row);
  }
  return c;
}

ValidationCase validateCase(const std::string& controller, const Scenario& reduced, const Scenario& multibody,
                            const ValidationTolerances& tolerances) {
  ValidationCase c;
  try {
    const RunResult r = runScenario(reduced);
    const RunResult m = runScenario(multibody);
    const BrakingAttitude attitude = measureBrakingAttitude(multibody, m.record);
    const RunResult ra = runScenario(withMeasuredAttitude(reduced, attitude));
    c = compareValidationRuns(reduced, r, multibody, m, ra, attitude, tolerances);
  } catch (const SimulationError& e) {
    c.scenario = multibody.name;
    c.error = e.what();
  }
  c.controller = controller;
  return c;
}

std::string validationCsv(const std::vector<ValidationCase>& cases) {
  std::ostringstream o;
  o << "scenario,controller,comparison,reduced,multibody,difference,tolerance,tolerance_kind,pass,"
       "reduced_attitude,difference_attitude,gap_closed,pitch_down_deg,cg_height_m,loaded_radius_m,reason,error\n";
  for (const ValidationCase& c : cases) {
    const std::string attitude = full(c.attitude.pitch_down_rad * 180.0 / M_PI) + "," + full(c.attitude.cg_height_m) +
                                 "," + full(c.attitude.loaded_radius_m);
    if (!c.error.empty()) {
      o << csvField(c.scenario) << "," << csvField(c.controller) << ",,,,,,,false,,,,,,,," << csvField(c.error) << "\n";
      continue;
    }
    for (const ValidationRow& r : c.rows) {
      const auto& k = *std::find_if(validationComparisons().begin(), validationComparisons().end(),
                                    [&](const ValidationComparison& x) { return x.name == r.comparison; });
      const bool rms = !k.relative;
      o << csvField(c.scenario) << "," << csvField(c.controller) << "," << r.comparison << ","
        << (rms ? "" : full(r.reduced)) << "," << full(r.multibody) << "," << full(r.difference) << ","
        << full(r.tolerance) << "," << (k.relative ? "relative" : "absolute") << "," << (r.pass ? "true" : "false")
        << "," << (rms ? "" : full(r.reduced_attitude)) << "," << full(r.difference_attitude) << ","
        << (r.gap_closed ? "true" : "false") << "," << attitude << "," << csvField(r.reason) << ",\n";
    }
  }
  return o.str();
}

std::string validationMarkdown(const std::vector<ValidationCase>& cases) {
  std::ostringstream o;
  int failed = 0;
  for (const ValidationCase& c : cases) failed += c.passed() ? 0 : 1;
  o << "# lgsim validate: the multibody model against the reduced model\n\n"
    << (failed == 0 ? "Every comparison passes.\n\n" : std::to_string(failed) + " of " + std::to_string(cases.size()) +
                                                           " cases have a failing comparison.\n\n")
    << "Relative differences are (multibody - reduced) / reduced; RMS differences are of the time histories. "
       "\"Measured attitude\": the reduced model re-run with the multibody run's loaded radius and braking attitude; "
       "\"closes\": the multibody value lies between the two reduced runs, or nearer the re-run.\n";
  for (const ValidationCase& c : cases) {
    o << "\n## " << c.scenario << ", " << c.controller << (c.passed() ? "" : " (FAILS)") << "\n\n";
    if (!c.error.empty()) {
      o << "A run failed: " << c.error << "\n";
      continue;
    }
    o << "Measured under braking: pitch " << fixed(c.attitude.pitch_down_rad * 180.0 / M_PI, 2)
      << " deg nose down, CG height " << fixed(c.attitude.cg_height_m, 3) << " m, loaded radius "
      << fixed(c.attitude.loaded_radius_m, 4) << " m.\n\n";
    o << "| comparison | reduced | multibody | difference | tolerance | result | measured attitude | difference | closes "
         "| reason |\n|---|---:|---:|---:|---:|---|---:|---:|---|---|\n";
    for (const ValidationRow& r : c.rows) {
      const auto& k = *std::find_if(validationComparisons().begin(), validationComparisons().end(),
                                    [&](const ValidationComparison& x) { return x.name == r.comparison; });
      const int digits = r.comparison.find("slip") != std::string::npos ? 4 : (k.relative ? 1 : 3);
      auto diff = [&](double d) { return k.relative ? fixed(100.0 * d, 2) + " %" : fixed(d, 4); };
      o << "| " << r.comparison << " | " << (k.relative ? fixed(r.reduced, digits) : "-") << " | "
        << (k.relative ? fixed(r.multibody, digits) : "-") << " | " << diff(r.difference) << " | "
        << (k.relative ? fixed(100.0 * r.tolerance, 2) + " %" : fixed(r.tolerance, 4)) << " | "
        << (r.pass ? "pass" : "**FAIL**") << " | " << (k.relative ? fixed(r.reduced_attitude, digits) : "-") << " | "
        << diff(r.difference_attitude) << " | " << (r.gap_closed ? "yes" : "no") << " | " << r.reason << " |\n";
    }
  }
  return o.str();
}

}  // namespace lgsim
