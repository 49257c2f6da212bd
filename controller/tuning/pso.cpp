#include "controller/tuning/pso.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "controller/tuning/thread_pool.hpp"

namespace lgsim {

std::string_view toString(PsoAlgorithm algorithm) {
  return algorithm == PsoAlgorithm::Standard ? "standard" : "improved";
}

bool findPsoAlgorithm(std::string_view name, PsoAlgorithm& out) {
  for (PsoAlgorithm a : {PsoAlgorithm::Standard, PsoAlgorithm::Improved}) {
    if (name == toString(a)) {
      out = a;
      return true;
    }
  }
  return false;
}

namespace {
void requireInRange(double value, double lo, double hi, const char* field) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(std::string("PsoSettings: ") + field + " must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
}
void requireNotAbove(double low_value, double high_value, const char* low_field, const char* high_field) {
  if (low_value > high_value) {
    throw std::invalid_argument(std::string("PsoSettings: ") + low_field + " must be <= " + high_field);
  }
}
}  // namespace

void PsoSettings::validate() const {
  if (algorithm != PsoAlgorithm::Standard && algorithm != PsoAlgorithm::Improved) {
    throw std::invalid_argument("PsoSettings: algorithm must be Standard or Improved");
  }
  requireInRange(particles, 2, 100000, "particles");
  requireInRange(iterations, 1, 100000, "iterations");
  requireInRange(threads, 0, 1024, "threads");
  requireInRange(w_start, 0.0, 1.0, "w_start");
  requireInRange(w_end, 0.0, 1.0, "w_end");
  requireNotAbove(w_end, w_start, "w_end", "w_start");
  requireInRange(c1, 0.0, 4.0, "c1");
  requireInRange(c2, 0.0, 4.0, "c2");
  requireInRange(c_max, 0.0, 4.0, "c_max");
  requireInRange(c_min, 0.0, 4.0, "c_min");
  requireNotAbove(c_min, c_max, "c_min", "c_max");
  requireInRange(w_max, 0.0, 1.0, "w_max");
  requireInRange(w_min, 0.0, 1.0, "w_min");
  requireNotAbove(w_min, w_max, "w_min", "w_max");
  if (!(std::isfinite(failure_penalty) && failure_penalty > 0.0)) {
    throw std::invalid_argument("PsoSettings: failure_penalty must be finite and > 0");
  }
}

PsoEvaluation PsoEvaluation::thrown(const std::string& message) {
  return {0.0, true, "exception: " + message, PsoFailureKind::Exception, message};
}

PsoEvaluation PsoEvaluation::thrownOfUnknownType() {
  const std::string unknown = "exception of unknown type";
  return {0.0, true, unknown, PsoFailureKind::Exception, unknown};
}

PsoEvaluation PsoEvaluation::nonFiniteFitness(double fitness) {
  return {0.0, true, "non-finite fitness " + std::to_string(fitness), PsoFailureKind::NonFiniteFitness, ""};
}

bool PsoIterationRecord::sameOutcome(const PsoIterationRecord& o) const {
  return iteration == o.iteration && swarm_best == o.swarm_best && swarm_mean == o.swarm_mean &&
         swarm_worst == o.swarm_worst && global_best == o.global_best && failed_evaluations == o.failed_evaluations;
}

bool PsoResult::sameOutcome(const PsoResult& o) const {
  return best_position == o.best_position && best_fitness == o.best_fitness && evaluations == o.evaluations &&
         failed_evaluations == o.failed_evaluations && first_failure == o.first_failure &&
         std::equal(seeded_evaluations.begin(), seeded_evaluations.end(), o.seeded_evaluations.begin(),
                    o.seeded_evaluations.end(),
                    [](const PsoEvaluation& a, const PsoEvaluation& b) {
                      return a.fitness == b.fitness && a.failed == b.failed && a.failure == b.failure &&
                             a.failure_kind == b.failure_kind && a.failure_message == b.failure_message;
                    }) &&
         history.size() == o.history.size() &&
         std::equal(history.begin(), history.end(), o.history.begin(),
                    [](const PsoIterationRecord& a, const PsoIterationRecord& b) { return a.sameOutcome(b); });
}

namespace {

/// Uniform numbers from std::mt19937_64 (whose output sequence the standard fixes) with our own mapping,
/// so that a seed gives the same numbers with every standard library.
class UniformStream {
 public:
  explicit UniformStream(std::uint64_t seed) : engine_(seed) {}
  /// The engine's state in the text form the standard defines for it (exact: reading it back continues the stream).
  [[nodiscard]] std::string state() const {
    std::ostringstream s;
    s << engine_;
    return s.str();
  }
  /// Continues the stream from state(); false when the text is not such a state.
  bool restore(const std::string& text) {
    std::istringstream s(text);
    std::mt19937_64 e;
    s >> e;
    if (s.fail()) return false;
    engine_ = e;
    return true;
  }
  /// In [0, 1): the top 53 bits of one draw.
  double next01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// In [lo, hi] (clamped against rounding).
  double between(double lo, double hi) { return std::clamp(lo + (hi - lo) * next01(), lo, hi); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

void evaluatePsoPositions(ThreadPool& pool, const PsoObjective& objective,
                          const std::vector<std::vector<double>>& positions, const std::vector<std::size_t>& indices,
                          std::vector<PsoEvaluation>& out) {
  if (out.size() != positions.size()) throw std::invalid_argument("evaluatePsoPositions: out and positions differ in size");
  pool.parallelFor(indices.size(), [&](std::size_t k) {
    const std::size_t i = indices[k];
    PsoEvaluation& e = out[i];
    e = PsoEvaluation{};
    try {
      const double f = objective(positions[i]);
      if (std::isfinite(f))
        e.fitness = f;
      else
        e = PsoEvaluation::nonFiniteFitness(f);
    } catch (const std::exception& ex) {
      e = PsoEvaluation::thrown(ex.what());
    } catch (...) {
      e = PsoEvaluation::thrownOfUnknownType();
    }
  });
}

namespace {

void requireCheckpointFits(const PsoCheckpoint& c, const PsoSettings& settings, const PsoBounds& bounds) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("PSO checkpoint: " + what); };
  if (c.next_iteration < 1 || c.next_iteration >= settings.iterations)
    fail("next iteration " + std::to_string(c.next_iteration) + " is not in [1, " + std::to_string(settings.iterations - 1) + "]");
  if (c.swarm.size() != static_cast<std::size_t>(settings.particles))
    fail(std::to_string(c.swarm.size()) + " particles for a swarm of " + std::to_string(settings.particles));
  for (const PsoParticle& p : c.swarm) {
    if (p.position.size() != bounds.size() || p.velocity.size() != bounds.size() || p.best_position.size() != bounds.size())
      fail("a particle does not have " + std::to_string(bounds.size()) + " coordinates");
  }
  if (c.result.history.size() != static_cast<std::size_t>(c.next_iteration))
    fail("the history does not hold one row per iteration done");
  if (c.result.best_position.size() != bounds.size()) fail("the global best does not have the bounds' dimension");
}

PsoResult runPsoFrom(const PsoObjective& objective, const PsoBounds& bounds, const PsoSettings& settings,
                     const PsoHooks& hooks, const PsoCheckpoint* from) {
  settings.validate();
  bounds.validate();
  if (!objective && !hooks.evaluate_batch) throw std::invalid_argument("runPso: objective is empty");

  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const double elapsed_before = from != nullptr ? from->elapsed_s : 0.0;  // a resumed run's clock continues
  const auto elapsed = [&] { return elapsed_before + std::chrono::duration<double>(Clock::now() - start).count(); };

  const std::size_t n_particles = static_cast<std::size_t>(settings.particles);
  const std::size_t n_dims = bounds.size();
  const int n_iterations = settings.iterations;
  const int last_move = n_iterations - 2;  // schedules of Eq. 23 and 26 run over moves 0 .. T-2
  const bool improved = settings.algorithm == PsoAlgorithm::Improved;

  std::size_t threads = settings.threads == 0 ? std::max(1u, std::thread::hardware_concurrency())
                                              : static_cast<std::size_t>(settings.threads);
  if (hooks.evaluate_batch) threads = 1;  // the batch evaluator does the work
  ThreadPool pool(std::min(threads, n_particles));

  UniformStream random(settings.seed);

  // Initial swarm: positions uniform in the bounds, velocities uniform in +-v_max (spec 10).
  std::vector<PsoParticle> swarm(from != nullptr ? 0 : n_particles);
  for (PsoParticle& p : swarm) {
    p.position.resize(n_dims);
    p.velocity.resize(n_dims);
    for (std::size_t j = 0; j < n_dims; ++j) {
      p.position[j] = random.between(bounds[j].lower, bounds[j].upper);
      p.velocity[j] = random.between(-bounds[j].v_max, bounds[j].v_max);
    }
    p.best_position = p.position;
    p.best_fitness = std::numeric_limits<double>::infinity();
  }
  if (from == nullptr) {
    if (settings.seeded_positions.size() > n_particles)
      throw std::invalid_argument("PsoSettings: " + std::to_string(settings.seeded_positions.size()) +
                                  " seeded positions for a swarm of " + std::to_string(n_particles));
    for (std::size_t i = 0; i < settings.seeded_positions.size(); ++i) {
      const std::vector<double>& x = settings.seeded_positions[i];
      if (x.size() != n_dims)
        throw std::invalid_argument("PsoSettings: seeded position " + std::to_string(i) + " has " +
                                    std::to_string(x.size()) + " coordinates, the bounds " + std::to_string(n_dims));
      for (std::size_t j = 0; j < n_dims; ++j)
        if (!(x[j] >= bounds[j].lower && x[j] <= bounds[j].upper))
          throw std::invalid_argument("PsoSettings: seeded position " + std::to_string(i) + " lies outside the bounds in " +
                                      (bounds[j].name.empty() ? "coordinate " + std::to_string(j) : bounds[j].name));
      swarm[i].position = x;
      swarm[i].best_position = x;
    }
  }

  PsoResult result;
  result.threads_used = pool.threadCount();
  result.best_fitness = std::numeric_limits<double>::infinity();
  result.history.reserve(static_cast<std::size_t>(n_iterations));
  int first_iteration = 0;
  if (from != nullptr) {
    // Where the interrupted run was: the moved swarm, the random stream, the result so far.
    requireCheckpointFits(*from, settings, bounds);
    if (!random.restore(from->random_state)) throw std::invalid_argument("PSO checkpoint: the random state does not read back");
    swarm = from->swarm;
    const std::size_t threads_used = result.threads_used;
    result = from->result;
    result.threads_used = threads_used;
    result.completed = true;
    first_iteration = from->next_iteration;
  }

  std::vector<PsoEvaluation> evaluations(n_particles);
  std::vector<std::vector<double>> positions(n_particles);
  std::vector<std::size_t> all_particles(n_particles);
  for (std::size_t i = 0; i < n_particles; ++i) all_particles[i] = i;
  // Evaluates the swarm into `evaluations`; a failure gets the penalty (spec 7, 10).
  const auto evaluateSwarm = [&] {
    for (std::size_t i = 0; i < n_particles; ++i) positions[i] = swarm[i].position;
    if (hooks.evaluate_batch) {
      evaluations = hooks.evaluate_batch(positions);
      if (evaluations.size() != n_particles)
        throw std::runtime_error("runPso: the batch evaluator returned " + std::to_string(evaluations.size()) +
                                 " evaluations for " + std::to_string(n_particles) + " particles");
      for (PsoEvaluation& e : evaluations) {
        if (!e.failed && !std::isfinite(e.fitness)) e = PsoEvaluation::nonFiniteFitness(e.fitness);
      }
    } else {
      evaluatePsoPositions(pool, objective, positions, all_particles, evaluations);
    }
    for (PsoEvaluation& e : evaluations)
      if (e.failed) e.fitness = settings.failure_penalty;
  };
  std::vector<double> inertia(n_particles);
  std::vector<double> r1(n_dims);
  std::vector<double> r2(n_dims);

  for (int t = first_iteration; t < n_iterations; ++t) {
    evaluateSwarm();
    if (t == 0)  // only a fresh run evaluates the seeds; a resumed one has them from its checkpoint's result
      result.seeded_evaluations.assign(evaluations.begin(),
                                       evaluations.begin() + static_cast<std::ptrdiff_t>(settings.seeded_positions.size()));

    // Serial reduction in particle order.
    PsoIterationRecord record;
    record.iteration = t;
    record.swarm_best = std::numeric_limits<double>::infinity();
    record.swarm_worst = -std::numeric_limits<double>::infinity();
    double sum = 0.0;
    for (std::size_t i = 0; i < n_particles; ++i) {
      const PsoEvaluation& e = evaluations[i];
      PsoParticle& p = swarm[i];
      p.fitness = e.fitness;
      if (e.failed) {
        ++record.failed_evaluations;
        if (result.first_failure.empty()) {
          result.first_failure = "iteration " + std::to_string(t) + ", particle " + std::to_string(i) + ": " + e.failure;
        }
      }
      pso::updatePersonalBest(p);
      if (p.best_fitness < result.best_fitness) {  // strict: a tie keeps the earlier global best
        result.best_fitness = p.best_fitness;
        result.best_position = p.best_position;
      }
      record.swarm_best = std::min(record.swarm_best, p.fitness);
      record.swarm_worst = std::max(record.swarm_worst, p.fitness);
      sum += p.fitness;
    }
    record.swarm_mean = sum / static_cast<double>(n_particles);
    record.global_best = result.best_fitness;
    result.evaluations += n_particles;
    result.failed_evaluations += record.failed_evaluations;
    record.wall_time_s = elapsed();
    result.history.push_back(record);
    if (hooks.progress) hooks.progress(record);

    if (t == n_iterations - 1) break;

    // Move to iteration t + 1.
    const double f_min = record.swarm_best;
    const double f_avg = record.swarm_mean;
    double c1 = settings.c1;
    double c2 = settings.c2;
    if (improved) {
      pso::naturalSelection(swarm);  // after the bests, before the velocity update (spec 10)
      c1 = c2 = pso::synchronousLearningFactor(t, last_move, settings.c_max, settings.c_min);  // Eq. 26
      for (std::size_t i = 0; i < n_particles; ++i) {
        inertia[i] = pso::adaptiveInertia(swarm[i].fitness, f_min, f_avg, settings.w_min, settings.w_max);  // Eq. 27
      }
    } else {
      std::fill(inertia.begin(), inertia.end(), pso::linearInertia(t, last_move, settings.w_start, settings.w_end));
    }
    for (std::size_t i = 0; i < n_particles; ++i) {
      for (std::size_t j = 0; j < n_dims; ++j) {
        r1[j] = random.next01();
        r2[j] = random.next01();
      }
      pso::updateVelocity(swarm[i], result.best_position, inertia[i], c1, c2, r1, r2, bounds);  // Eq. 22
      pso::moveWithinBounds(swarm[i], bounds);
    }
    if (hooks.inspect) {
      hooks.inspect(PsoSwarmView{t, swarm, inertia, c1, c2, f_min, f_avg, result.best_position});
    }
    if (hooks.checkpoint) {
      PsoCheckpoint c{t + 1, swarm, random.state(), result, elapsed()};
      c.result.wall_time_s = c.elapsed_s;
      if (!hooks.checkpoint(c)) {
        result.completed = false;
        break;
      }
    }
  }

  result.wall_time_s = elapsed();
  return result;
}

}  // namespace

PsoResult runPso(const PsoObjective& objective, const PsoBounds& bounds, const PsoSettings& settings,
                 const PsoHooks& hooks) {
  return runPsoFrom(objective, bounds, settings, hooks, nullptr);
}

PsoResult resumePso(const PsoObjective& objective, const PsoBounds& bounds, const PsoSettings& settings,
                    const PsoCheckpoint& checkpoint, const PsoHooks& hooks) {
  return runPsoFrom(objective, bounds, settings, hooks, &checkpoint);
}

}  // namespace lgsim
