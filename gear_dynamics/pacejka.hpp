// Pacejka "magic formula" for the longitudinal tire-runway friction coefficient.
// Reference: spec section 2; the paper's Eq. 10 (mu(lambda), with Eq. 9's slip).
#pragma once

#include <cmath>
#include <string>
#include <string_view>

namespace lgsim {

/// Magic-formula coefficients mu(lambda) = D sin(C atan(B lambda)).
struct PacejkaCoefficients {
  double B = 0.0;  ///< B: stiffness factor [-], > 0
  double C = 0.0;  ///< C: shape factor [-], in (1, 3): C > 1 gives a peak at a slip below 1
  double D = 0.0;  ///< D: peak friction coefficient [-], in (0, 1.5]

  /// Throws FieldRangeError naming the field when a coefficient is out of range.
  void validate() const;

  /// mu(lambda); odd in lambda (a driven wheel pushes), finite for every finite lambda.
  [[nodiscard]] double mu(double slip) const { return D * std::sin(C * std::atan(B * slip)); }
  /// d mu / d lambda.
  [[nodiscard]] double dMuDSlip(double slip) const;
  /// Slip of the friction peak, lambda* = tan(pi / (2 C)) / B (spec 2).
  [[nodiscard]] double peakSlip() const;
  /// Peak friction mu(lambda*) = D.
  [[nodiscard]] double peakMu() const { return D; }

  bool operator==(const PacejkaCoefficients&) const = default;
};

/// The named runway conditions of spec section 2: "dry", "wet", "ice".
/// Returns false when the name is not one of them.
bool findNamedCondition(std::string_view name, PacejkaCoefficients& out);

/// "dry|wet|ice" for messages.
std::string namedConditionList();

}  // namespace lgsim
