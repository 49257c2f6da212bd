// `lgsim validate`'s check of the 3D model (spec 12, issue 14): a symmetric scenario (both runway sides alike; a
// ground or a touchdown start) run on the planar multibody model and on multibody3d with the same controller must
// agree, stop distance within 0.5 % and mean loads (and a touchdown's spin-up drag) within 1 % (each main wheel of the 3D model against the planar model's per
// wheel). The tolerances are the spec's own, not a tolerances-file entry: on a symmetric runway the two models are
// the same equations (the 3D model's left and right legs are the planar model's lumped leg split in two), so any
// gap is an error, not physics.
#pragma once

#include <string>
#include <vector>

#include "scenarios/scenario.hpp"

namespace lgsim {

inline constexpr double kValidation3dStopTolerance = 0.005;  ///< relative, stop distance
inline constexpr double kValidation3dLoadTolerance = 0.01;   ///< relative, mean main and nose loads

struct Validation3dRow {
  std::string comparison;   ///< "stop_distance_m", "main_load_mean_N", "main_load_mean_right_N", "nose_load_mean_N",
                            ///< and for a touchdown "spin_up_drag_peak_N"
  double planar = 0.0;      ///< the planar multibody model's value
  double three_d = 0.0;     ///< the 3D model's (main load: the left wheel's; the right's is checked equal too)
  double difference = 0.0;  ///< (three_d - planar) / planar
  double tolerance = 0.0;
  bool pass = false;
};

struct Validation3dCase {
  std::string scenario, controller;
  std::vector<Validation3dRow> rows;  ///< empty when error is set
  std::string error;                  ///< a run failed: its message
  [[nodiscard]] bool passed() const;
};

/// True when the 3D check applies to `sc`: a runway whose two sides are alike. Ground and touchdown starts alike: both
/// begin wings level on the centreline with no lateral or yaw motion (LandingSystem3d::makeTrimmedState,
/// makeTouchdownState), so the 3D run stays the planar one.
[[nodiscard]] bool isSymmetricScenario(const Scenario& sc);

/// Runs `planar` (model multibody) and `three_d` (the same scenario, model multibody3d) and compares them. A
/// SimulationError becomes the case's error.
[[nodiscard]] Validation3dCase validate3dCase(const std::string& controller, const Scenario& planar,
                                              const Scenario& three_d);

/// validation_3d.csv: `scenario, controller, comparison, planar, multibody3d, difference, tolerance, pass, error`.
[[nodiscard]] std::string validation3dCsv(const std::vector<Validation3dCase>& cases);

}  // namespace lgsim
