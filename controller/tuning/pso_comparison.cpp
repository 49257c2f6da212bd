#include "controller/tuning/pso_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lgsim {

PsoConvergenceBand summariseGlobalBest(std::span<const PsoResult> runs) {
  if (runs.empty()) throw std::invalid_argument("summariseGlobalBest: no run");
  const std::size_t n_iterations = runs.front().history.size();
  for (const PsoResult& r : runs) {
    if (r.history.size() != n_iterations) {
      throw std::invalid_argument("summariseGlobalBest: runs have different numbers of iterations");
    }
  }
  const double n = static_cast<double>(runs.size());
  PsoConvergenceBand band;
  band.mean.resize(n_iterations);
  band.std_dev.resize(n_iterations);
  band.min.resize(n_iterations);
  band.max.resize(n_iterations);
  for (std::size_t t = 0; t < n_iterations; ++t) {
    double sum = 0.0;
    double lo = runs.front().history[t].global_best;
    double hi = lo;
    for (const PsoResult& r : runs) {
      const double g = r.history[t].global_best;
      sum += g;
      lo = std::min(lo, g);
      hi = std::max(hi, g);
    }
    const double mean = sum / n;
    double squares = 0.0;
    for (const PsoResult& r : runs) {
      const double d = r.history[t].global_best - mean;
      squares += d * d;
    }
    band.mean[t] = mean;
    band.std_dev[t] = runs.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    band.min[t] = lo;
    band.max[t] = hi;
  }
  return band;
}

PsoSeedStudy runPsoOverSeeds(const PsoObjective& objective, const PsoBounds& bounds, const PsoSettings& settings,
                             std::span<const std::uint64_t> seeds, const PsoHooks& hooks) {
  if (seeds.empty()) throw std::invalid_argument("runPsoOverSeeds: seeds must not be empty");
  PsoSeedStudy study;
  study.algorithm = settings.algorithm;
  study.seeds.assign(seeds.begin(), seeds.end());
  study.runs.reserve(seeds.size());
  PsoSettings s = settings;
  for (std::uint64_t seed : seeds) {
    s.seed = seed;
    study.runs.push_back(runPso(objective, bounds, s, hooks));
  }
  study.global_best = summariseGlobalBest(study.runs);
  return study;
}

PsoAlgorithmComparison comparePsoAlgorithms(const PsoObjective& objective, const PsoBounds& bounds,
                                            const PsoSettings& settings, std::span<const std::uint64_t> seeds,
                             const PsoHooks& hooks) {
  PsoSettings s = settings;
  PsoAlgorithmComparison comparison;
  s.algorithm = PsoAlgorithm::Standard;
  comparison.standard = runPsoOverSeeds(objective, bounds, s, seeds, hooks);
  s.algorithm = PsoAlgorithm::Improved;
  comparison.improved = runPsoOverSeeds(objective, bounds, s, seeds, hooks);
  return comparison;
}

}  // namespace lgsim
