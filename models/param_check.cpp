#include "models/param_check.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace lgsim {

void requireInRange(const std::string& field, double value, double lo, double hi, bool lo_open, bool hi_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
  if (ok) return;
  std::ostringstream msg;
  msg << field << " = " << value << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi
      << (hi_open ? ")" : "]");
  // The field's stem: its name without the unit suffix that follows the last '_' when it has one
  // (mass_kg -> mass); names without unit (B, slip_ref) are their own stem.
  std::string stem = field;
  // Longest suffix first, so "_Nm_per_Pa" wins over "_Pa" and "_m2" over "_m".
  static const std::vector<std::string> kUnits = {"_Nm_per_MPa", "_Nm_per_Pa", "_N_per_mps2", "_N_per_mps",
                                                  "_MPa_per_s", "_Pa_per_s", "_Ns2pm2", "_kgpm3", "_kgm2",
                                                  "_Nspm", "_mps2", "_radps", "_Pa_s", "_MPa", "_Npm", "_Nms",
                                                  "_mps", "_deg", "_kg", "_m2", "_m3", "_Pa", "_Nm", "_Hz",
                                                  "_m", "_s", "_N", "_L"};
  for (const auto& u : kUnits) {
    if (stem.size() > u.size() && stem.compare(stem.size() - u.size(), u.size(), u) == 0) {
      stem = stem.substr(0, stem.size() - u.size());
      break;
    }
  }
  throw FieldRangeError(stem, msg.str());
}

}  // namespace lgsim
