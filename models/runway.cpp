#include "models/runway.hpp"

#include <limits>
#include <stdexcept>

namespace lgsim {

const char* runwaySideName(RunwaySide side) { return side == RunwaySide::Left ? "left" : "right"; }

Runway::Runway(std::vector<RunwaySegment> segments, bool by_time, double half_width_m)
    : segments_(std::move(segments)), by_time_(by_time), half_width_m_(half_width_m) {
  if (!(half_width_m_ > 0.0)) throw std::invalid_argument("a runway's half width must be > 0");
  if (segments_.empty()) throw std::invalid_argument("a runway needs at least one segment");
  for (RunwaySide side : {RunwaySide::Left, RunwaySide::Right}) {
    std::vector<std::size_t>& list = side_lists_[side == RunwaySide::Left ? 0 : 1];
    for (std::size_t i = 0; i < segments_.size(); ++i)
      if (segments_[i].covers(side)) list.push_back(i);
    const std::string which = std::string("the ") + runwaySideName(side) + " side";
    if (list.empty()) throw std::invalid_argument(which + " has no segment");
    if (segments_[list.front()].from != 0.0) throw std::invalid_argument(which + "'s first segment must start at 0");
    for (std::size_t k = 1; k < list.size(); ++k) {
      if (!(segments_[list[k]].from > segments_[list[k - 1]].from))
        throw std::invalid_argument(which + "'s segments must be in increasing order of their start");
    }
  }
}

double Runway::firstSplitFrom() const {
  // Both sides are piecewise constant and continuous from the right: they differ somewhere iff they differ at
  // one of either side's starts.
  double first = std::numeric_limits<double>::infinity();
  for (const auto& list : side_lists_) {
    for (std::size_t i : list) {
      const double from = segments_[i].from;
      const double x = by_time_ ? 0.0 : from, t = by_time_ ? from : 0.0;
      if (!(segmentAt(x, t, RunwaySide::Left).tire == segmentAt(x, t, RunwaySide::Right).tire) && from < first)
        first = from;
    }
  }
  return first;
}

bool Runway::isSplit() const { return firstSplitFrom() < std::numeric_limits<double>::infinity(); }

}  // namespace lgsim
