#include "scenarios/run/loads.hpp"
#include "scenarios/run/full_precision.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "models/ground_loads.hpp"
#include "scenarios/run/runner.hpp"

namespace lgsim {
namespace {

std::string full(double v) { return fullPrecision(v); }

std::size_t column(const RunRecord& rec, const std::string& name) {
  const auto it = std::find(rec.extra_columns.begin(), rec.extra_columns.end(), name);
  if (it == rec.extra_columns.end())
    throw std::invalid_argument("lgsim loads needs the multibody model's column " + name);
  return static_cast<std::size_t>(it - rec.extra_columns.begin());
}

/// Eqs. 2-3 (models/ground_loads.hpp) with the braking force given instead of mu n Fzm, and the geometry given:
/// moments about the nose contact, n Fzm (a + b) = (W - Fy) b + Fs hs - T0 ht - F_b hc; Fzf = W - Fy - n Fzm.
/// With F_b = mu n Fzm this is Eq. 2's n Fzm = ((W - Fy) b + Fs hs - T0 ht) / (a + b + mu hc).
GearLoads quasiStaticFromBrakingForce(const AircraftParams& ac, const AirframeForces& f, double braking_N, double a,
                                      double b, double hc) {
  const double supported = ac.weight_N() - f.lift_N;
  const double n_fzm = (supported * b + f.chute_N * ac.geometry.chute_line_above_cg_m -
                        f.thrust_N * ac.geometry.thrust_line_above_cg_m - braking_N * hc) /
                       (a + b);
  GearLoads loads;
  loads.main_per_wheel_N = n_fzm / ac.braked_wheels;
  loads.nose_N = supported - n_fzm;
  return loads;
}

}  // namespace

std::vector<LoadsRow> computeLoadsRows(const Scenario& sc, const RunRecord& rec) {
  const std::size_t i_pitch = column(rec, "pitch_deg"), i_height = column(rec, "cg_height_m");
  const AircraftParams& ac = sc.setup.aircraft;
  const double a = ac.geometry.main_gear_aft_m, b = ac.geometry.nose_gear_ahead_m, hc = ac.geometry.cg_height_m;
  std::vector<LoadsRow> out;
  const auto& rows = rec.rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const OutputRow& r = rows[i];
    LoadsRow l;
    l.t_s = r.t_s;
    l.v_mps = r.v_mps;
    const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < rows.size() ? i + 1 : i;
    const double dt = rows[hi].t_s - rows[lo].t_s;
    l.deceleration_mps2 = dt > 0.0 ? -(rows[hi].v_mps - rows[lo].v_mps) / dt : 0.0;
    l.pitch_deg = r.extra[i_pitch];
    l.cg_height_m = r.extra[i_height];
    l.nose_load_N = r.Fz_nose_N;
    l.main_load_N = r.Fz_main_N;
    const AirframeForces f = airframeForces(ac, r.v_mps, sc.setup.chute.outAt(r.t_s));
    // The braking force on all wheels that gives this deceleration (spec 3: m v_dot = T0 - Fxa - Fs - F_b).
    const double braking = ac.mass_kg * l.deceleration_mps2 + f.thrust_N - f.drag_N - f.chute_N;
    const GearLoads nominal = quasiStaticFromBrakingForce(ac, f, braking, a, b, hc);
    l.nose_quasi_static_N = nominal.nose_N;
    l.main_quasi_static_N = nominal.main_per_wheel_N;
    // Nose down by theta, the contacts (on the runway, hc' below the CG) move hc' theta aft against the CG.
    const double theta_down = -l.pitch_deg * M_PI / 180.0, h = l.cg_height_m;
    l.nose_quasi_static_attitude_N =
        quasiStaticFromBrakingForce(ac, f, braking, a + h * theta_down, b - h * theta_down, h).nose_N;
    l.mu = r.mu;
    const GearLoads eq = quasiStaticGearLoads(ac, f, r.mu);
    l.nose_eq3_N = eq.nose_N;
    l.main_eq2_N = eq.main_per_wheel_N;
    l.nose_static_N = ac.weight_N() * a / (a + b);
    l.main_static_N = ac.weight_N() * b / (a + b) / ac.braked_wheels;
    out.push_back(l);
  }
  return out;
}

PitchModeIdentification identifyPitchDamping(const std::vector<LoadsRow>& rows, double t_brake_s) {
  PitchModeIdentification id;
  // The extrema of the pitch after brake application (where its difference changes sign).
  std::vector<double> value, when;
  double theta0 = 0.0;
  bool have0 = false;
  for (std::size_t i = 1; i + 1 < rows.size() && value.size() < 3; ++i) {
    if (rows[i].t_s < t_brake_s) continue;
    if (!have0) {
      theta0 = rows[i - 1].t_s >= t_brake_s ? rows[i - 1].pitch_deg : rows[i].pitch_deg;
      have0 = true;
    }
    const double d0 = rows[i].pitch_deg - rows[i - 1].pitch_deg, d1 = rows[i + 1].pitch_deg - rows[i].pitch_deg;
    if (d0 * d1 < 0.0) {
      value.push_back(rows[i].pitch_deg);
      when.push_back(rows[i].t_s);
    }
  }
  if (value.size() < 3) return id;
  const double t1 = value[0], t2 = value[1], t3 = value[2];
  const double r = (t3 - t2) / (t1 - t2);
  if (!(r > 0.0 && r < 1.0)) return id;
  const double delta = -std::log(r);
  id.identified = true;
  id.zeta = delta / std::sqrt(M_PI * M_PI + delta * delta);
  id.period_s = when[2] - when[0];
  id.f_formula = 1.0 + std::exp(-M_PI * id.zeta / std::sqrt(1.0 - id.zeta * id.zeta));  // = 1 + r
  // Aitken's extrapolation of a geometric sequence of extrema gives the settled pitch.
  const double settled = (t1 * t3 - t2 * t2) / (t1 + t3 - 2.0 * t2);
  if (settled != theta0) id.f_simulated = (t1 - theta0) / (settled - theta0);
  return id;
}

double far25_493NoseLoad(const AircraftParams& ac, double f, double mu) {
  // 14 CFR 25.493(e): A = the CG to nose-wheel distance, B = the CG to main-wheel distance, E = the CG height.
  const double A = ac.geometry.nose_gear_ahead_m, B = ac.geometry.main_gear_aft_m, E = ac.geometry.cg_height_m;
  return ac.weight_N() / (A + B) * (B + f * mu * A * E / (A + B + mu * E));
}

LoadsSummary summarizeLoads(const Scenario& sc, const RunRecord& rec, const std::vector<LoadsRow>& rows,
                            const std::vector<LoadsRow>& ident_rows, double ident_t_brake_s) {
  LoadsSummary s;
  bool first = true;
  for (const LoadsRow& r : rows) {
    if (r.t_s < rec.t_brake_s) continue;
    if (first || r.nose_load_N > s.nose_load_peak_N) {
      s.nose_load_peak_N = r.nose_load_N;
      s.nose_load_peak_time_s = r.t_s - rec.t_brake_s;
      s.nose_quasi_static_at_peak_N = r.nose_quasi_static_N;
      s.nose_eq3_at_peak_N = r.nose_eq3_N;
    }
    s.main_load_min_N = first ? r.main_load_N : std::min(s.main_load_min_N, r.main_load_N);
    first = false;
  }
  const AircraftParams& ac = sc.setup.aircraft;
  s.nose_load_peak_ratio_static = s.nose_load_peak_N / (ac.weight_N() * ac.staticNoseShare());
  s.dynamic_factor = s.nose_eq3_at_peak_N > 0.0 ? s.nose_load_peak_N / s.nose_eq3_at_peak_N : 0.0;
  s.dynamic_factor_deceleration =
      s.nose_quasi_static_at_peak_N > 0.0 ? s.nose_load_peak_N / s.nose_quasi_static_at_peak_N : 0.0;

  s.pitch = identifyPitchDamping(ident_rows, ident_t_brake_s);
  // The nose load's braking increment's overshoot in the step run (against Eq. 3 at the peak's instant).
  double before = 0.0, peak = 0.0, steady = 0.0;
  bool have_before = false;
  for (const LoadsRow& r : ident_rows) {
    if (r.t_s < ident_t_brake_s) continue;
    if (!have_before) {
      before = r.nose_load_N;
      have_before = true;
    }
    if (r.nose_load_N > peak) {
      peak = r.nose_load_N;
      steady = r.nose_eq3_N;
    }
  }
  if (have_before && steady != before) s.pitch.f_nose_simulated = (peak - before) / (steady - before);
  s.far25_493_nose_load_N = far25_493NoseLoad(ac, s.pitch.identified ? s.pitch.f_formula : 2.0);
  s.far25_493_nose_load_f2_N = far25_493NoseLoad(ac, 2.0);
  return s;
}

LoadsStudy runLoadsStudy(const Scenario& scenario) {
  Scenario sc = scenario;
  sc.model = "multibody";
  const RunResult run = runScenario(sc);
  LoadsStudy study;
  study.rows = computeLoadsRows(sc, run.record);
  if (sc.setup.pilot_rise_time_s > 0.0) {
    // The pitch mode is identified from a sudden application (14 CFR 25.493(d)): the same run with a step.
    Scenario step = sc;
    step.setup.pilot_rise_time_s = 0.0;
    const RunResult r_step = runScenario(step);
    study.summary = summarizeLoads(sc, run.record, study.rows, computeLoadsRows(step, r_step.record),
                                   r_step.record.t_brake_s);
  } else {
    study.summary = summarizeLoads(sc, run.record, study.rows, study.rows, run.record.t_brake_s);
  }
  return study;
}

std::string loadsCsv(const std::vector<LoadsRow>& rows) {
  std::ostringstream o;
  o << "t_s,v_mps,deceleration_mps2,mu,pitch_deg,cg_height_m,nose_load_N,nose_eq3_N,nose_quasi_static_N,"
       "nose_quasi_static_attitude_N,nose_static_N,main_load_N,main_eq2_N,main_quasi_static_N,main_static_N\n";
  for (const LoadsRow& r : rows)
    o << full(r.t_s) << "," << full(r.v_mps) << "," << full(r.deceleration_mps2) << "," << full(r.mu) << ","
      << full(r.pitch_deg) << "," << full(r.cg_height_m) << "," << full(r.nose_load_N) << "," << full(r.nose_eq3_N)
      << "," << full(r.nose_quasi_static_N) << "," << full(r.nose_quasi_static_attitude_N) << ","
      << full(r.nose_static_N) << "," << full(r.main_load_N) << "," << full(r.main_eq2_N) << ","
      << full(r.main_quasi_static_N) << "," << full(r.main_static_N) << "\n";
  return o.str();
}

const std::vector<std::string>& loadsSummaryColumns() {
  static const std::vector<std::string> c = {"nose_load_peak_N",
                                             "nose_load_peak_ratio_static",
                                             "dynamic_factor",
                                             "dynamic_factor_deceleration",
                                             "nose_load_peak_time_s",
                                             "nose_eq3_at_peak_N",
                                             "nose_quasi_static_at_peak_N",
                                             "main_load_min_N",
                                             "pitch_damping_ratio",
                                             "pitch_period_s",
                                             "dynamic_response_factor_formula",
                                             "dynamic_response_factor_simulated",
                                             "dynamic_response_factor_nose",
                                             "far25_493_nose_load_N",
                                             "far25_493_nose_load_f2_N"};
  return c;
}

std::vector<std::string> loadsSummaryCells(const LoadsSummary& s) {
  return {full(s.nose_load_peak_N),      full(s.nose_load_peak_ratio_static), full(s.dynamic_factor),
          full(s.dynamic_factor_deceleration), full(s.nose_load_peak_time_s), full(s.nose_eq3_at_peak_N),
          full(s.nose_quasi_static_at_peak_N), full(s.main_load_min_N),  full(s.pitch.zeta),
          full(s.pitch.period_s),        full(s.pitch.f_formula),            full(s.pitch.f_simulated),
          full(s.pitch.f_nose_simulated), full(s.far25_493_nose_load_N),     full(s.far25_493_nose_load_f2_N)};
}

std::string loadsSummaryJson(const LoadsSummary& s) {
  nlohmann::json j;
  j["nose_load_peak_N"] = s.nose_load_peak_N;
  j["nose_load_peak_ratio_static"] = s.nose_load_peak_ratio_static;
  j["dynamic_factor"] = s.dynamic_factor;
  j["dynamic_factor_deceleration"] = s.dynamic_factor_deceleration;
  j["nose_eq3_at_peak_N"] = s.nose_eq3_at_peak_N;
  j["nose_load_peak_time_s"] = s.nose_load_peak_time_s;
  j["nose_quasi_static_at_peak_N"] = s.nose_quasi_static_at_peak_N;
  j["main_load_min_N"] = s.main_load_min_N;
  j["pitch_identified"] = s.pitch.identified;
  j["pitch_damping_ratio"] = s.pitch.zeta;
  j["pitch_period_s"] = s.pitch.period_s;
  j["dynamic_response_factor_formula"] = s.pitch.f_formula;
  j["dynamic_response_factor_simulated"] = s.pitch.f_simulated;
  j["dynamic_response_factor_nose"] = s.pitch.f_nose_simulated;
  j["far25_493_nose_load_N"] = s.far25_493_nose_load_N;
  j["far25_493_nose_load_f2_N"] = s.far25_493_nose_load_f2_N;
  return j.dump(2) + "\n";
}

}  // namespace lgsim
