// Which skids the valve owns and which the controller does (spec 11, "What no causal controller can avoid";
// issue 10 item 6). At every high-to-low friction step a run meets while braking, the causal bound
// (gear_dynamics/release_bound.hpp) is computed for the run's own plant from the state at the first control
// sample on the lower segment: the braked wheel alone, the command zero from that sample on (a causal
// controller cannot release earlier), the commands already in the valve's delay line still arriving, the plant's
// valve, torque gain, wheel and tire law, the load held (the plant's at that sample) and the hub decelerating as
// over the sample before.
// Beside it, what the run did in the window after the step; each deep skid and lock of the run is then counted
// as unavoidable (it starts within the window after a step whose bound stays above 0.3 for more than 50 ms,
// or, for a lock, whose bound reaches 0.95; a step excuses one skid and one lock, the first in its window) or
// avoidable (all others).
#pragma once

#include <string>
#include <vector>

#include "models/run_record.hpp"

namespace lgsim {

struct Scenario;

/// A deep skid or lock of the run starting this long after a step is the step's [s]: the bound's excursions
/// last at most about 0.13 s at the slow corners of spec 11, and a controller's reaction adds to the start.
inline constexpr double kFrictionStepWindow_s = 0.25;
/// How long the bound follows the released wheel [s] (it has spun back up well before).
inline constexpr double kFrictionStepBoundHorizon_s = 0.5;

struct FrictionStep {
  double t_s = 0.0;    ///< the first control sample on the lower segment
  double x_m = 0.0;    ///< runway distance of the braked wheel's contact there
  double v_mps = 0.0;  ///< hub speed there
  std::string from, to;  ///< the conditions before and after
  double bound_peak_slip = 0.0;
  double bound_time_above_0p3_s = 0.0;
  double bound_lock_s = 0.0;
  double run_peak_slip = 0.0;          ///< over the window's braking samples
  double run_time_above_0p3_s = 0.0;   ///< samples above 0.3 in the window, and the rest of a stretch running past it
  double run_lock_s = 0.0;             ///< samples at or above 0.95, likewise
};

/// A stretch of contiguous braking samples (from brake application) above a slip threshold.
struct SlipExcursion {
  double t_start_s = 0.0;
  long samples = 0;
};

/// Every stretch of braking samples with slip above `threshold` (at or above it when `inclusive`); the metrics'
/// deep skids are those longer than 50 ms (spec 8), the locks every stretch at or above 0.95.
[[nodiscard]] std::vector<SlipExcursion> slipExcursions(const RunRecord& record, double threshold, bool inclusive);

struct FrictionStepReport {
  std::vector<FrictionStep> steps;
  int deep_skids_unavoidable = 0;
  int deep_skids_avoidable = 0;
  int wheel_locks_unavoidable = 0;
  int wheel_locks_avoidable = 0;
};

[[nodiscard]] FrictionStepReport frictionSteps(const Scenario& scenario, const RunRecord& record);

}  // namespace lgsim
