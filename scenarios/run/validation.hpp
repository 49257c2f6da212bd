// `lgsim validate` (issue 11): the multibody model against the reduced model on the same scenario and
// controller. Each comparison has a tolerance with its physical reason (scenarios/validation/tolerances.yaml,
// read by scenarios/io/validation_tolerances_file), and beside it the reduced model re-run with the multibody
// run's measured loaded radius and braking attitude: the effects the reduced model's fixed geometry leaves out
// (docs/model.md, "Models agree where they should" in the README). Where that re-run moves the reduced model onto
// or past the multibody figure, the geometry explains the gap; what remains is pitch and strut dynamics.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "models/run_record.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

/// One comparison of validation.csv: its name (the quantity's snake_case name with its unit suffix), the
/// tolerances file's key (the stem) and whether the tolerance is a fraction of the reduced model's value.
struct ValidationComparison {
  std::string name;      ///< validation.csv's `comparison` cell, e.g. "stop_distance_m"
  std::string key;       ///< the tolerances file's section, e.g. "stop_distance"
  bool relative = true;  ///< tolerance relative to the reduced model's value; else absolute, in the name's unit
  std::string unit;      ///< the absolute tolerance's unit suffix ("mps", "" for slip)
};

/// Every comparison, in the order of validation.csv (the last, the bracketing check, see validateCase).
[[nodiscard]] const std::vector<ValidationComparison>& validationComparisons();

struct ValidationTolerance {
  double value = 0.0;   ///< a fraction (relative) or in the comparison's unit (absolute), >= 0
  std::string reason;   ///< the physical effect that allows it
};
/// By ValidationComparison::key; every key present (the loader requires them all).
using ValidationTolerances = std::map<std::string, ValidationTolerance>;

/// What the multibody run measured under braking, for the reduced model's re-run (the bracketing of
/// tests/test_multibody_vs_reduced.cpp): over the output rows from 1 s on (after the start transient) on the
/// runway condition the rollout starts on, while v > the stop speed.
struct BrakingAttitude {
  double pitch_down_rad = 0.0;   ///< theta: mean nose-down pitch [rad]
  double cg_height_m = 0.0;      ///< hc': mean CG height [m]
  double loaded_radius_m = 0.0;  ///< R: R0 - mean Fz_main / k_t, the main tire's mean loaded radius [m]
  int rows = 0;                  ///< rows averaged (0: nothing measured, the re-run keeps the nominal geometry)
};
[[nodiscard]] BrakingAttitude measureBrakingAttitude(const Scenario& multibody, const RunRecord& record);

/// The reduced scenario with that attitude: a + hc' theta, b - hc' theta, hc', r = R (the contacts move hc' theta
/// aft relative to the CG when the fuselage pitches nose down by theta; the wheel rolls on its loaded radius).
[[nodiscard]] Scenario withMeasuredAttitude(Scenario reduced, const BrakingAttitude& attitude);

/// One comparison of one case.
struct ValidationRow {
  std::string comparison;  ///< ValidationComparison::name
  double reduced = 0.0;    ///< the reduced model's value (for an RMS difference: 0)
  double multibody = 0.0;  ///< the multibody model's value (for an RMS difference: the RMS)
  double difference = 0.0; ///< (multibody - reduced) / reduced for relative, multibody - reduced for absolute
  double tolerance = 0.0;
  bool pass = false;       ///< |difference| <= tolerance
  /// The same comparison against the reduced model with the measured attitude (withMeasuredAttitude).
  double reduced_attitude = 0.0;
  double difference_attitude = 0.0;
  /// The re-run closes the gap: the multibody value lies between the two reduced ones, or is nearer the re-run's.
  bool gap_closed = false;
  std::string reason;      ///< the tolerance's reason
};

struct ValidationCase {
  std::string scenario, controller;
  std::vector<ValidationRow> rows;  ///< empty when error is set
  BrakingAttitude attitude;
  std::string error;                ///< a run failed (numerical trouble): its message
  [[nodiscard]] bool passed() const;
};

/// The three runs' results (reduced, multibody, reduced with the multibody's measured attitude) compared.
[[nodiscard]] ValidationCase compareValidationRuns(const Scenario& reduced, const RunResult& r,
                                                   const Scenario& multibody, const RunResult& m,
                                                   const RunResult& r_attitude, const BrakingAttitude& attitude,
                                                   const ValidationTolerances& tolerances);

/// Runs `reduced` and `multibody` (the same scenario on each model), measures the attitude, re-runs the reduced
/// model with it and compares (compareValidationRuns). A SimulationError becomes the case's error.
[[nodiscard]] ValidationCase validateCase(const std::string& controller, const Scenario& reduced,
                                          const Scenario& multibody, const ValidationTolerances& tolerances);

/// RMS over the multibody rows t <= both ends, while both speeds exceed `v_min`, of a row quantity's difference
/// from the reduced record (linear interpolation in time) [the quantity's unit].
[[nodiscard]] double rowRmsDifference(const RunRecord& multibody, const RunRecord& reduced, double v_min,
                                      double (*quantity)(const OutputRow&));

/// validation.csv (one row per case and comparison) and validation.md.
[[nodiscard]] std::string validationCsv(const std::vector<ValidationCase>& cases);
[[nodiscard]] std::string validationMarkdown(const std::vector<ValidationCase>& cases);

}  // namespace lgsim
