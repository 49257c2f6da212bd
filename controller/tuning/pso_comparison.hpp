// Standard against improved PSO over several seeds: mean and spread of the best-so-far curves per
// iteration, the comparison of Figure 8 of Xu et al. 2022 (section 4.2) made statistical.
// Reference: spec section 7; spec 10 notes that Table 3's velocity limits blunt this comparison.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "controller/tuning/pso.hpp"

namespace lgsim {

/// Per-iteration statistics of the global best so far (PsoIterationRecord::global_best) over runs.
/// Every vector has one entry per iteration.
struct PsoConvergenceBand {
  std::vector<double> mean;     ///< mean over the runs
  std::vector<double> std_dev;  ///< sample standard deviation (n - 1 in the denominator); 0 for one run
  std::vector<double> min;      ///< best run
  std::vector<double> max;      ///< worst run
};

/// Statistics of the global-best curves of `runs`, which must all have the same number of iterations
/// (std::invalid_argument otherwise, or when there is no run).
[[nodiscard]] PsoConvergenceBand summariseGlobalBest(std::span<const PsoResult> runs);

/// Runs of one algorithm, one per seed.
struct PsoSeedStudy {
  PsoAlgorithm algorithm = PsoAlgorithm::Improved;
  std::vector<std::uint64_t> seeds;
  std::vector<PsoResult> runs;  ///< runs[k] used seeds[k]
  PsoConvergenceBand global_best;
};

/// One run per seed with `settings` (its seed replaced by each of `seeds`, which must not be empty).
/// Runs one after the other; each evaluates its swarm on settings.threads threads.
[[nodiscard]] PsoSeedStudy runPsoOverSeeds(const PsoObjective& objective, const PsoBounds& bounds,
                                           const PsoSettings& settings, std::span<const std::uint64_t> seeds,
                                           const PsoHooks& hooks = {});

struct PsoAlgorithmComparison {
  PsoSeedStudy standard;
  PsoSeedStudy improved;
};

/// runPsoOverSeeds for both algorithms with the same seeds and otherwise the same settings
/// (settings.algorithm is ignored).
[[nodiscard]] PsoAlgorithmComparison comparePsoAlgorithms(const PsoObjective& objective, const PsoBounds& bounds,
                                                          const PsoSettings& settings,
                                                          std::span<const std::uint64_t> seeds,
                                                          const PsoHooks& hooks = {});

}  // namespace lgsim
