#include "models/runway.hpp"

#include <stdexcept>

namespace lgsim {

Runway::Runway(std::vector<RunwaySegment> segments, bool by_time) : segments_(std::move(segments)), by_time_(by_time) {
  if (segments_.empty()) throw std::invalid_argument("a runway needs at least one segment");
  if (segments_.front().from != 0.0) throw std::invalid_argument("the first segment must start at 0");
  for (std::size_t i = 1; i < segments_.size(); ++i) {
    if (!(segments_[i].from > segments_[i - 1].from))
      throw std::invalid_argument("segments must be in increasing order of their start");
  }
}

}  // namespace lgsim
