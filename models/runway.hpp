// A runway as a list of friction segments, laid out by distance or by time, each on both sides of the centreline
// or on one (a split-mu runway: the left and right main wheels roll on different friction).
// Reference: spec section 2 ("A runway is a list of segments"), section 9 (the mixed runway) and section 12
// ("a segment may name a side ... so a split-mu runway is two lists").
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "gear_dynamics/pacejka.hpp"

namespace lgsim {

/// A side of the runway's centreline, looking along the landing direction.
enum class RunwaySide { Left, Right };

/// "left" or "right".
[[nodiscard]] const char* runwaySideName(RunwaySide side);

struct RunwaySegment {
  double from = 0.0;          ///< start: a distance along the runway [m] or a time [s] (see Runway::by_time)
  std::string condition;      ///< "dry", "wet", "ice" or "custom"
  PacejkaCoefficients tire;   ///< the magic-formula coefficients on this segment
  /// The side this segment covers (scenario key `side: left | right`); none: both sides.
  std::optional<RunwaySide> side;
  [[nodiscard]] bool covers(RunwaySide s) const { return !side || *side == s; }
};

class Runway {
 public:
  /// Half the runway's paved width (scenario key `runway.half_width_m`) [m]: a 45 m runway, the usual width of a
  /// main military or airline runway.
  static constexpr double kDefaultHalfWidth_m = 22.5;

  Runway() = default;
  /// Segments in file order. Each side's own list (the segments that cover it, in the given order) must start at 0
  /// and increase in `from`; half_width_m > 0. Throws std::invalid_argument otherwise.
  Runway(std::vector<RunwaySegment> segments, bool by_time, double half_width_m = kDefaultHalfWidth_m);

  /// Index into segments() of the segment under a point on `side` at runway distance x [m] at time t [s].
  /// (Inline: the models look the segment up at every evaluation of their right-hand side.)
  [[nodiscard]] std::size_t segmentIndexAt(double x_m, double t_s, RunwaySide side) const {
    const double where = by_time_ ? t_s : x_m;
    const std::vector<std::size_t>& list = side_lists_[side == RunwaySide::Left ? 0 : 1];
    std::size_t k = 0;
    while (k + 1 < list.size() && where >= segments_[list[k + 1]].from) ++k;
    return list[k];
  }
  [[nodiscard]] const RunwaySegment& segmentAt(double x_m, double t_s, RunwaySide side) const {
    return segments_[segmentIndexAt(x_m, t_s, side)];
  }
  /// The planar models' lookup (one lumped main wheel on the centreline): the left side's segment, which is the
  /// right side's too on every runway they accept (not isSplit()). On a split runway it is the left side's only: a
  /// caller that may see one (the run's metrics and S_ideal in a multibody3d run) must name its side.
  [[nodiscard]] std::size_t segmentIndexAt(double x_m, double t_s) const {
    return segmentIndexAt(x_m, t_s, RunwaySide::Left);
  }
  [[nodiscard]] const RunwaySegment& segmentAt(double x_m, double t_s) const {
    return segments_[segmentIndexAt(x_m, t_s)];
  }
  /// Every segment, in file order (both sides').
  [[nodiscard]] const std::vector<RunwaySegment>& segments() const { return segments_; }
  /// The indices into segments() of the segments that cover `side`, in increasing `from`.
  [[nodiscard]] const std::vector<std::size_t>& sideSegments(RunwaySide side) const {
    return side_lists_[side == RunwaySide::Left ? 0 : 1];
  }
  [[nodiscard]] bool byTime() const { return by_time_; }
  /// Distance from the centreline to either edge of the pavement [m]; the planar models never leave the centreline.
  [[nodiscard]] double halfWidth_m() const { return half_width_m_; }
  /// True when the two sides' friction (B, C, D) differ anywhere: a split-mu runway, which only a model with a left
  /// and a right main wheel (multibody3d) can run.
  [[nodiscard]] bool isSplit() const;
  /// The first start (distance or time) at which the two sides differ; only meaningful when isSplit().
  [[nodiscard]] double firstSplitFrom() const;

 private:
  std::vector<RunwaySegment> segments_;
  std::array<std::vector<std::size_t>, 2> side_lists_;  // [left, right]
  bool by_time_ = false;
  double half_width_m_ = kDefaultHalfWidth_m;
};

}  // namespace lgsim
