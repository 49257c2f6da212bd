#include "gear_dynamics/pacejka.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void PacejkaCoefficients::validate() const {
  requireInRange("B", "", B, 0.0, 1000.0, true);
  requireInRange("C", "", C, 1.0, 3.0, true, true);  // C > 1: a friction peak below full lock
  requireInRange("D", "", D, 0.0, 1.5, true);
}

double PacejkaCoefficients::dMuDSlip(double slip) const {
  const double bs = B * slip;
  return D * std::cos(C * std::atan(bs)) * C * B / (1.0 + bs * bs);
}

double PacejkaCoefficients::peakSlip() const { return std::tan(std::numbers::pi / (2.0 * C)) / B; }

namespace {
// Spec section 2 table.
constexpr std::array<std::pair<std::string_view, PacejkaCoefficients>, 3> kNamedConditions{{
    {"dry", {14.0326, 1.5344, 0.8}},
    {"wet", {8.2098, 2.0192, 0.4}},
    {"ice", {7.201788, 2.0875, 0.2}},
}};
}  // namespace

bool findNamedCondition(std::string_view name, PacejkaCoefficients& out) {
  for (const auto& [n, c] : kNamedConditions) {
    if (n == name) {
      out = c;
      return true;
    }
  }
  return false;
}

std::string namedConditionList() {
  std::string s;
  for (const auto& [n, c] : kNamedConditions) {
    if (!s.empty()) s += "|";
    s += n;
  }
  return s;
}

}  // namespace lgsim
