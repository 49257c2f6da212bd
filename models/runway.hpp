// A runway as a list of friction segments, laid out by distance or by time.
// Reference: spec section 2 ("A runway is a list of segments") and section 9 (the mixed runway).
#pragma once

#include <string>
#include <vector>

#include "gear_dynamics/pacejka.hpp"

namespace lgsim {

struct RunwaySegment {
  double from = 0.0;          ///< start: a distance along the runway [m] or a time [s] (see Runway::by_time)
  std::string condition;      ///< "dry", "wet", "ice" or "custom"
  PacejkaCoefficients tire;   ///< the magic-formula coefficients on this segment
};

class Runway {
 public:
  Runway() = default;
  /// Segments in increasing `from`, the first from 0. Throws std::invalid_argument otherwise.
  Runway(std::vector<RunwaySegment> segments, bool by_time);

  /// Index of the segment under a point at runway distance x [m] at time t [s].
  /// (Inline: the reduced model looks the segment up at every evaluation of its right-hand side.)
  [[nodiscard]] std::size_t segmentIndexAt(double x_m, double t_s) const {
    const double where = by_time_ ? t_s : x_m;
    std::size_t k = 0;
    while (k + 1 < segments_.size() && where >= segments_[k + 1].from) ++k;
    return k;
  }
  [[nodiscard]] const RunwaySegment& segmentAt(double x_m, double t_s) const {
    return segments_[segmentIndexAt(x_m, t_s)];
  }
  [[nodiscard]] const std::vector<RunwaySegment>& segments() const { return segments_; }
  [[nodiscard]] bool byTime() const { return by_time_; }

 private:
  std::vector<RunwaySegment> segments_;
  bool by_time_ = false;
};

}  // namespace lgsim
