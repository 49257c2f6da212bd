#include "scenarios/run/validation_3d.hpp"

#include <cmath>
#include <sstream>

#include "gear_dynamics/errors.hpp"
#include "models/brake_port.hpp"
#include "scenarios/run/full_precision.hpp"
#include "scenarios/run/runner.hpp"

namespace lgsim {

bool Validation3dCase::passed() const {
  if (!error.empty()) return false;
  for (const Validation3dRow& r : rows)
    if (!r.pass) return false;
  return true;
}

bool isSymmetricScenario(const Scenario& sc) { return !sc.setup.runway.isSplit(); }

namespace {
Validation3dRow compare(const std::string& name, double planar, double three_d, double tolerance) {
  Validation3dRow r;
  r.comparison = name;
  r.planar = planar;
  r.three_d = three_d;
  r.difference = planar != 0.0 ? (three_d - planar) / planar : three_d - planar;
  r.tolerance = tolerance;
  r.pass = std::abs(r.difference) <= tolerance;
  return r;
}
}  // namespace

Validation3dCase validate3dCase(const std::string& controller, const Scenario& planar, const Scenario& three_d) {
  Validation3dCase c;
  c.scenario = planar.name;
  c.controller = controller;
  try {
    const RunResult p = runScenario(planar), t = runScenario(three_d);
    c.rows.push_back(compare("stop_distance_m", p.metrics.stop_distance_m, t.metrics.stop_distance_m,
                             kValidation3dStopTolerance));
    c.rows.push_back(compare("main_load_mean_N", p.metrics.main_load_mean_N, t.metrics.main_load_mean_N,
                             kValidation3dLoadTolerance));
    // The right wheel's mean load from its own samples (from brake application on; the summary's keys are the left
    // wheel's).
    c.rows.push_back(compare("main_load_mean_right_N", p.metrics.main_load_mean_N,
                             t.channel_metrics.at(kRightChannel).main_load_mean_N, kValidation3dLoadTolerance));
    c.rows.push_back(compare("nose_load_mean_N", p.metrics.nose_load_mean_N, t.metrics.nose_load_mean_N,
                             kValidation3dLoadTolerance));
    // A touchdown: the spin-up drag of both main wheels (a load, the spec's 1 %).
    if (planar.setup.initial.touchdown)
      c.rows.push_back(compare("spin_up_drag_peak_N", p.record.extra_summary.at("spin_up_drag_peak_N").get<double>(),
                               t.record.extra_summary.at("spin_up_drag_peak_N").get<double>(),
                               kValidation3dLoadTolerance));
  } catch (const SimulationError& e) {
    c.rows.clear();
    c.error = e.what();
  }
  return c;
}

std::string validation3dCsv(const std::vector<Validation3dCase>& cases) {
  std::ostringstream o;
  o << "scenario,controller,comparison,planar,multibody3d,difference,tolerance,pass,error\n";
  for (const Validation3dCase& c : cases) {
    if (!c.error.empty()) {
      std::string e = c.error;
      for (char& ch : e)
        if (ch == '"' || ch == '\n') ch = '\'';
      o << c.scenario << "," << c.controller << ",,,,,,false,\"" << e << "\"\n";
      continue;
    }
    for (const Validation3dRow& r : c.rows)
      o << c.scenario << "," << c.controller << "," << r.comparison << "," << fullPrecision(r.planar) << ","
        << fullPrecision(r.three_d) << "," << fullPrecision(r.difference) << "," << fullPrecision(r.tolerance) << ","
        << (r.pass ? "true" : "false") << ",\n";
  }
  return o.str();
}

}  // namespace lgsim
