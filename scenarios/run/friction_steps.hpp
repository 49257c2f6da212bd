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

#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/release_bound.hpp"
#include "models/run_record.hpp"

namespace lgsim {

struct Scenario;

/// A deep skid or lock of the run starting this long after a step is the step's [s]: the bound's excursions
/// last at most about 0.13 s at the slow corners of spec 11, and a controller's reaction adds to the start.
inline constexpr double kFrictionStepWindow_s = 0.25;
/// How long the bound follows the released wheel [s] (it has spun back up well before).
inline constexpr double kFrictionStepBoundHorizon_s = 0.5;
/// The reaction times at which the bound is also computed [s] (how much a controller's time to notice the step
/// adds; README, "How much of the causal bound a reacting controller keeps"). The classification uses the bound
/// itself (reaction 0), as spec 11 defines it.
inline constexpr std::array<double, 4> kFrictionStepReactionTimes_s = {0.002, 0.005, 0.010, 0.020};

struct FrictionStep {
  double t_s = 0.0;    ///< the first control sample on the lower segment
  double x_m = 0.0;    ///< runway distance of the braked wheel's contact there
  double v_mps = 0.0;  ///< hub speed there
  std::string from, to;  ///< the conditions before and after
  double bound_peak_slip = 0.0;
  double bound_time_above_0p3_s = 0.0;
  double bound_lock_s = 0.0;
  /// The bound for a controller that keeps its last command for kFrictionStepReactionTimes_s[i], then releases.
  std::array<ReleaseBoundResult, kFrictionStepReactionTimes_s.size()> bound_reacting{};
  double run_peak_slip = 0.0;          ///< over the window's braking samples
  double run_time_above_0p3_s = 0.0;   ///< samples above 0.3 in the window, and the rest of a stretch running past it
  double run_lock_s = 0.0;             ///< samples at or above 0.95, likewise
};

/// A stretch of contiguous braking samples (from brake application) above a slip threshold.
struct SlipExcursion {
  double t_start_s = 0.0;
  long samples = 0;
};

/// Follows the stretches of braking samples with slip above `threshold` (at or above it when `inclusive`) as the
/// samples arrive; the metrics' deep skids are those longer than 50 ms (spec 8), the locks every stretch at or
/// above 0.95.
class SlipExcursionTracker {
 public:
  SlipExcursionTracker(double threshold, bool inclusive) : threshold_(threshold), inclusive_(inclusive) {}
  /// A sample from the brake application on: the stretch it ends, if it ends one.
  [[nodiscard]] std::optional<SlipExcursion> add(const ControlSample& c);
  /// The end of the samples: the stretch still open, if any.
  [[nodiscard]] std::optional<SlipExcursion> finish();

 private:
  [[nodiscard]] std::optional<SlipExcursion> close();
  double threshold_;
  bool inclusive_;
  SlipExcursion open_;
};

struct FrictionStepReport {
  std::vector<FrictionStep> steps;
  int deep_skids_unavoidable = 0;
  int deep_skids_avoidable = 0;
  int wheel_locks_unavoidable = 0;
  int wheel_locks_avoidable = 0;
};

/// The friction-step report as the samples arrive (see the top of this file). It keeps the steps met, the windows
/// still open after them and the commands still in the valve's delay line, nothing that grows with simulated time.
class FrictionStepAccumulator {
 public:
  explicit FrictionStepAccumulator(const Scenario& scenario);
  /// The brake is applied at the next sample: steps and skids before it do not count.
  void brakeApplied();
  /// Every sample in time order; `counting` from the brake application on.
  void sample(const ControlSample& c, bool counting);
  /// A deep skid (longer than 50 ms) or a lock of the run, once it has ended: counted as unavoidable when a step
  /// before it excuses it, else as avoidable.
  void countDeepSkid(const SlipExcursion& skid) { ++(excused(skid.t_start_s, false) ? report_.deep_skids_unavoidable : report_.deep_skids_avoidable); }
  void countLock(const SlipExcursion& lock) { ++(excused(lock.t_start_s, true) ? report_.wheel_locks_unavoidable : report_.wheel_locks_avoidable); }
  [[nodiscard]] const FrictionStepReport& report() const { return report_; }

 private:
  struct IssuedCommand {
    double t_s = 0.0;
    double command_Pa = 0.0;
  };
  /// The bound from sample `c`, the first on the lower segment (`previous` the one before it).
  /// `reaction_s` > 0: the last command before the step held that long, then zero.
  [[nodiscard]] ReleaseBoundResult boundAt(const ControlSample& c, const ControlSample& previous,
                                           const PacejkaCoefficients& tire, double reaction_s = 0.0) const;
  /// A step excuses at most one deep skid and one lock: the first that starts in its window (a second one there is
  /// the controller's: it did not recover).
  [[nodiscard]] bool excused(double t_start_s, bool lock);

  const Scenario& sc_;
  double h_;
  FrictionStepReport report_;
  std::vector<char> skid_used_, lock_used_;  ///< per step
  std::vector<std::size_t> open_windows_;    ///< steps whose window is still being followed
  std::deque<IssuedCommand> delay_line_;     ///< the latest command at the valve, and those issued since
  std::optional<ControlSample> previous_;
};

}  // namespace lgsim
