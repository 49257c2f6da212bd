#include "controller/tuning/pso_bounds.hpp"

#include <cmath>
#include <stdexcept>

namespace lgsim {

void PsoBounds::validate() const {
  if (dimensions.empty()) throw std::invalid_argument("PsoBounds: dimensions must not be empty");
  for (std::size_t j = 0; j < dimensions.size(); ++j) {
    const PsoDimension& d = dimensions[j];
    const std::string where = "PsoBounds: dimension " + std::to_string(j) + (d.name.empty() ? "" : " (" + d.name + ")");
    if (!std::isfinite(d.lower)) throw std::invalid_argument(where + ": lower must be finite");
    if (!std::isfinite(d.upper)) throw std::invalid_argument(where + ": upper must be finite");
    if (!(d.lower < d.upper)) throw std::invalid_argument(where + ": lower must be < upper");
    if (!(std::isfinite(d.v_max) && d.v_max > 0.0)) throw std::invalid_argument(where + ": v_max must be finite and > 0");
  }
}

PsoBounds adrcTable3Bounds() {
  return PsoBounds{{
      {"k1", 0.5, 300.0, 1.0},
      {"k2", 0.5, 300.0, 1.0},
      {"beta01", 50.0, 200.0, 2.0},
      {"beta02", 50.0, 1000.0, 5.0},
      {"beta03", 50.0, 4000.0, 5.0},
  }};
}

}  // namespace lgsim
