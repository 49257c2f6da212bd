// `lgsim loads` (issue 11): how load moves between the nose and main gear in the multibody model, against the
// quasi-static loads of Eqs. 2-3 (models/ground_loads.hpp) at each instant's deceleration, and against the nose
// reaction 14 CFR 25.493(e) prescribes for a sudden application of maximum braking (docs/model.md, "Braked roll:
// the dynamic nose load").
#pragma once

#include <string>
#include <vector>

#include "models/run_record.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

/// One row of loads.csv (an output row of the multibody run).
struct LoadsRow {
  double t_s = 0.0;
  double v_mps = 0.0;
  double deceleration_mps2 = 0.0;  ///< -dv/dt of the CG (central difference of the rows)
  double pitch_deg = 0.0;
  double cg_height_m = 0.0;
  double nose_load_N = 0.0;        ///< nose tire's vertical load
  double main_load_N = 0.0;        ///< one braked main wheel's
  /// Eqs. 2-3 with the braking force that gives this deceleration (n mu Fzm = m d + T0 - Fxa - Fs), nominal a, b, hc.
  double nose_quasi_static_N = 0.0;
  double main_quasi_static_N = 0.0;  ///< per braked wheel
  /// The same at the instant's attitude: a + hc' theta, b - hc' theta, hc' (theta nose down, hc' the CG height).
  double nose_quasi_static_attitude_N = 0.0;
  double mu = 0.0;                   ///< friction coefficient at the braked wheel
  /// Eqs. 2-3 as the reduced model uses them, at this instant's speed and friction coefficient mu (nominal a, b, hc).
  double nose_eq3_N = 0.0;
  double main_eq2_N = 0.0;           ///< per braked wheel
  double nose_static_N = 0.0;        ///< W a / (a + b): standing, no lift, no braking
  double main_static_N = 0.0;        ///< W b / (a + b) / n
};

/// The pitch mode identified from a sudden brake application (see identifyPitchDamping).
struct PitchModeIdentification {
  bool identified = false;      ///< the pitch's first three extrema after brake application were found
  double zeta = 0.0;            ///< damping ratio from the logarithmic decrement
  double period_s = 0.0;        ///< damped period (from the first to the third extremum)
  double f_formula = 0.0;       ///< 1 + exp(-pi zeta / sqrt(1 - zeta^2)) (14 CFR 25.493(e))
  /// The simulated overshoot of the pitch step: (theta_1 - theta_0) / (theta_inf - theta_0), theta_0 at brake
  /// application, theta_1 the first extremum, theta_inf the settled pitch (Aitken's extrapolation of the extrema).
  double f_simulated = 0.0;
  /// The same for the nose load's braking increment: (peak - Fzf(t_brake)) / (Eq. 3 at the peak - Fzf(t_brake)).
  double f_nose_simulated = 0.0;
};

/// The per-run figures of loads_summary (README "Load transfer").
struct LoadsSummary {
  double nose_load_peak_N = 0.0;
  double nose_load_peak_ratio_static = 0.0;  ///< peak / (W a / (a + b))
  double dynamic_factor = 0.0;               ///< peak / nose_eq3_N at the peak's instant
  double dynamic_factor_deceleration = 0.0;  ///< peak / nose_quasi_static_N at the peak's instant
  double nose_load_peak_time_s = 0.0;        ///< from brake application
  double main_load_min_N = 0.0;              ///< per braked wheel, from brake application on
  double nose_eq3_at_peak_N = 0.0;
  double nose_quasi_static_at_peak_N = 0.0;
  PitchModeIdentification pitch;             ///< from the run with brakes.rise_time_s = 0
  double far25_493_nose_load_N = 0.0;        ///< V_N with mu = 0.8 and f = pitch.f_formula
  double far25_493_nose_load_f2_N = 0.0;     ///< V_N with f = 2.0 (the rule's default)
};

/// The loads of every output row of a multibody run of `scenario`.
[[nodiscard]] std::vector<LoadsRow> computeLoadsRows(const Scenario& scenario, const RunRecord& record);

/// The pitch mode's damping from the pitch response after brake application (docs/model.md 6.4.1): its first three
/// extrema theta_1..3 give the ratio of successive half-cycle amplitudes r = (theta_3 - theta_2) / (theta_1 -
/// theta_2) (peak to peak, so that the slow drift of the settled pitch does not enter), the decrement per half
/// period delta = -ln r, zeta = delta / sqrt(pi^2 + delta^2), so that f = 1 + r.
[[nodiscard]] PitchModeIdentification identifyPitchDamping(const std::vector<LoadsRow>& rows, double t_brake_s);

/// 14 CFR 25.493(e): V_N = W / (A + B) [B + f mu A E / (A + B + mu E)], A the CG to nose-wheel distance (our b),
/// B the CG to main-wheel distance (our a), E the CG height (hc), mu = 0.8, W the weight [N].
[[nodiscard]] double far25_493NoseLoad(const AircraftParams& ac, double f, double mu = 0.8);

/// Summary figures of one run's rows (pitch: from `identification_rows`, the run with a step application).
[[nodiscard]] LoadsSummary summarizeLoads(const Scenario& scenario, const RunRecord& record,
                                          const std::vector<LoadsRow>& rows,
                                          const std::vector<LoadsRow>& identification_rows, double identification_t_brake_s);

/// One study: the scenario on the multibody model, and (when its brakes.rise_time_s is not 0) the same with a step,
/// for the pitch-mode identification. Throws SimulationError on numerical trouble.
struct LoadsStudy {
  std::vector<LoadsRow> rows;
  LoadsSummary summary;
};
[[nodiscard]] LoadsStudy runLoadsStudy(const Scenario& scenario);

[[nodiscard]] std::string loadsCsv(const std::vector<LoadsRow>& rows);
/// The summary's keys as JSON text (loads_summary.json), exact numbers.
[[nodiscard]] std::string loadsSummaryJson(const LoadsSummary& s);
/// The columns of the --vary table (loads_vary.csv after the varied keys) and one row's cells, full precision.
[[nodiscard]] const std::vector<std::string>& loadsSummaryColumns();
[[nodiscard]] std::vector<std::string> loadsSummaryCells(const LoadsSummary& s);

}  // namespace lgsim
