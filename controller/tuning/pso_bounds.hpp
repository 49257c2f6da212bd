// Search box of the particle swarm optimiser: per-coordinate position bounds and velocity limits.
// Reference: spec section 7 (Table 3 of Xu et al. 2022 is the default box of the ADRC vector).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace lgsim {

/// One coordinate of the search space. Positions are clipped to [lower, upper] and velocities to
/// [-v_max, v_max] (spec 7).
struct PsoDimension {
  std::string name;    ///< label for reports and CSV headers (e.g. "k1"); may be empty
  double lower = 0.0;  ///< X_min: lowest position, finite, < upper
  double upper = 1.0;  ///< X_max: highest position, finite, > lower
  double v_max = 0.1;  ///< V_max: largest |V| (a step per iteration), finite, > 0

  bool operator==(const PsoDimension&) const = default;
};

/// The search box: one PsoDimension per coordinate of the tuned vector.
struct PsoBounds {
  std::vector<PsoDimension> dimensions;

  [[nodiscard]] std::size_t size() const { return dimensions.size(); }
  [[nodiscard]] const PsoDimension& operator[](std::size_t j) const { return dimensions[j]; }

  /// Throws std::invalid_argument naming the coordinate and the field when out of range, or when
  /// there is no coordinate.
  void validate() const;

  bool operator==(const PsoBounds&) const = default;
};

/// Table 3 of Xu et al. 2022 (spec 7), the default box of the ADRC vector, in this order:
/// k1, k2 in [0.5, 300], |v| <= 1; beta01 in [50, 200], |v| <= 2; beta02 in [50, 1000], |v| <= 5;
/// beta03 in [50, 4000], |v| <= 5.
/// The k bounds are the paper's, i.e. for its printed compensation u = u0 - z3/b0 (spec 6: k_paper =
/// k_canonical / b0). Spec 7 and 10: these velocity limits move a coordinate at most T v_max in T
/// iterations, so a 50-iteration search is largely its initial sampling.
[[nodiscard]] PsoBounds adrcTable3Bounds();

}  // namespace lgsim
