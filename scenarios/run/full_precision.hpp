// A number written so that reading it back gives the same double (the machine-readable csv files).
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace lgsim {

/// 17 significant digits: enough to round-trip any double.
[[nodiscard]] inline std::string fullPrecision(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}

}  // namespace lgsim
