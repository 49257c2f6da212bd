// Particle swarm optimiser (minimisation), standard and improved, for tuning controller parameters.
// Reference: Xu et al. 2022 section 4.2 (Eqs. 21-27) as corrected and completed by spec section 7
// "PSO tuning", section 9 (errata of Eqs. 22 and 27) and section 10 "PSO details".
//
// Iteration t = 0 .. T-1 (T = PsoSettings::iterations) evaluates the swarm in parallel, updates the
// personal and global bests and records a history row; after every iteration but the last the swarm
// moves (improved PSO: natural selection, then adaptive inertia; both: velocity update of Eq. 22 and
// clipped move). So a run costs N T evaluations (50 x 50 = 2500 for the paper's settings), and the
// schedules of Eq. 23 and Eq. 26 run over the T - 1 moves: the first move uses w_start and c_max, the
// last w_end and c_min. The adaptive inertia of a particle (Eq. 27) uses its current fitness after
// natural selection (a replaced particle carries the fitness it copied) and the f_min and f_avg of the
// iteration's evaluation.
//
// Reproducibility (spec 7): every random number comes from one std::mt19937_64 seeded with
// PsoSettings::seed, drawn on the calling thread in a fixed order (initial swarm: for each particle, for
// each coordinate, a position then a velocity; each move: for each particle, for each coordinate, r1
// then r2), mapped to [0, 1) as (bits >> 11) 2^-53. Only the objective runs on the pool's threads;
// every reduction is serial in particle order. So the result is bit-identical for a seed whatever the
// number of threads, provided the objective is a deterministic function of its argument.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controller/tuning/pso_bounds.hpp"
#include "controller/tuning/pso_laws.hpp"

namespace lgsim {

enum class PsoAlgorithm {
  Standard,  ///< linear inertia (Eq. 23), c1 = c2 constant
  Improved,  ///< the paper's: synchronous learning factors (Eq. 26), adaptive inertia (Eq. 27), selection
};

/// "standard" or "improved".
[[nodiscard]] std::string_view toString(PsoAlgorithm algorithm);
/// Parses "standard" or "improved"; returns false for any other name.
bool findPsoAlgorithm(std::string_view name, PsoAlgorithm& out);

/// Settings of one run. Defaults: spec section 7 (swarm 50, iterations 50, the paper's constants).
struct PsoSettings {
  PsoAlgorithm algorithm = PsoAlgorithm::Improved;  ///< which update laws
  int particles = 50;      ///< N: swarm size, in [2, 100000]
  int iterations = 50;     ///< T: iterations, each one evaluation of the swarm, in [1, 100000]
  std::uint64_t seed = 1;  ///< seed of the std::mt19937_64 that draws every random number; any value
  int threads = 1;         ///< threads evaluating the objective, caller included; 0 = hardware concurrency;
                           ///< in [0, 1024]; never changes the result

  // Standard PSO (Eq. 23; c1, c2 constant).
  double w_start = 0.9;  ///< w_start: inertia at the first move, in [0, 1], >= w_end
  double w_end = 0.4;    ///< w_end: inertia at the last move, in [0, 1]
  double c1 = 2.0;       ///< c1: cognitive learning factor, in [0, 4]
  double c2 = 2.0;       ///< c2: social learning factor, in [0, 4]

  // Improved PSO (Eq. 26 and Eq. 27 with the sign corrected, spec 9).
  double c_max = 2.2;   ///< c_max: c1 = c2 at the first move, in [0, 4], >= c_min
  double c_min = 0.8;   ///< c_min: c1 = c2 at the last move, in [0, 4]
  double w_max = 0.9;   ///< w_max: inertia of a particle at or above the mean fitness, in [0, 1], >= w_min
  double w_min = 0.36;  ///< w_min: inertia of the best particle, in [0, 1]

  /// Starting positions for the first particles (a refinement seeds the point it refines, so the search cannot
  /// end worse than where it started). The initial draws are made as usual and then replaced, so the random
  /// stream, and every other particle, is the same as without them. At most `particles`; each inside the bounds.
  std::vector<std::vector<double>> seeded_positions;

  /// Fitness given to an evaluation that throws or returns NaN or an infinity; finite, > 0. Choose it
  /// above any fitness a successful evaluation can return.
  double failure_penalty = 1e12;

  /// Throws std::invalid_argument naming the field when out of range.
  void validate() const;
};

/// The objective to minimise: fitness of a position (one value per coordinate of the bounds). It is
/// called concurrently from several threads when PsoSettings::threads != 1, so it must be safe for that
/// (no shared mutable state without a lock). It may throw: see PsoSettings::failure_penalty.
using PsoObjective = std::function<double(const std::vector<double>&)>;

/// How an evaluation of the objective failed.
enum class PsoFailureKind {
  None,              ///< it did not
  Exception,         ///< the objective threw
  NonFiniteFitness,  ///< it returned NaN or an infinity
};

/// What one evaluation of the objective gave. A failure (an exception, NaN or an infinity) carries its kind and
/// message; the swarm gives it PsoSettings::failure_penalty as its fitness. Made by the factories below, so that
/// the fields agree.
struct PsoEvaluation {
  double fitness = 0.0;
  bool failed = false;
  /// "" unless failed: the failure as PsoResult::first_failure words it ("exception: WHAT", "exception of unknown
  /// type", "non-finite fitness F").
  std::string failure;
  PsoFailureKind failure_kind = PsoFailureKind::None;
  /// An Exception's own message, for a caller that reports it without the wording: WHAT, or "exception of
  /// unknown type" for a throw of something that is not a std::exception. "" for the other kinds.
  std::string failure_message;

  /// The objective threw a std::exception whose what() is `message`.
  [[nodiscard]] static PsoEvaluation thrown(const std::string& message);
  /// The objective threw something that is not a std::exception.
  [[nodiscard]] static PsoEvaluation thrownOfUnknownType();
  /// The objective returned `fitness`, NaN or an infinity.
  [[nodiscard]] static PsoEvaluation nonFiniteFitness(double fitness);
};

class ThreadPool;

/// Evaluates the objective at positions[indices[k]] into out[indices[k]] for each k, on the pool's threads
/// (out must be as long as positions). What runPso does with its own pool; a PsoBatchEvaluator spreading a
/// batch over processes can call it for its share.
void evaluatePsoPositions(ThreadPool& pool, const PsoObjective& objective,
                          const std::vector<std::vector<double>>& positions, const std::vector<std::size_t>& indices,
                          std::vector<PsoEvaluation>& out);

/// Evaluates a whole batch of positions (one per particle, in particle order) and returns one PsoEvaluation per
/// position in the same order. runPso calls it, on the calling thread, instead of evaluating the swarm on its own
/// pool: a way to spread the evaluations over several processes (cli/ does it with MPI). The swarm stays
/// reproducible as long as out[i] depends on positions[i] only.
using PsoBatchEvaluator = std::function<std::vector<PsoEvaluation>(const std::vector<std::vector<double>>& positions)>;

/// One row of the convergence history (convergence.csv).
struct PsoIterationRecord {
  int iteration = 0;          ///< t, from 0
  double swarm_best = 0.0;    ///< min f(X_i) over the swarm evaluated at this iteration
  double swarm_mean = 0.0;    ///< mean f(X_i), penalties included
  double swarm_worst = 0.0;   ///< max f(X_i)
  double global_best = 0.0;   ///< best fitness found so far (non-increasing in t)
  double wall_time_s = 0.0;   ///< seconds since the start of the run, at the end of this iteration's reduction
  std::size_t failed_evaluations = 0;  ///< failures at this iteration

  /// Equality of everything but the wall time (for reproducibility checks).
  [[nodiscard]] bool sameOutcome(const PsoIterationRecord& other) const;
};

struct PsoResult {
  std::vector<double> best_position;   ///< G: best position found
  double best_fitness = 0.0;           ///< f(G)
  std::size_t evaluations = 0;         ///< objective calls, N T
  std::size_t failed_evaluations = 0;  ///< calls that threw or returned a non-finite value (penalised)
  std::string first_failure;           ///< message of the first failure (lowest iteration, then particle); "" if none
  /// The first evaluation of each of PsoSettings::seeded_positions, in their order: where a refinement started,
  /// kept so that no caller has to run the objective there again. A failure has the penalty as its fitness.
  std::vector<PsoEvaluation> seeded_evaluations;
  double wall_time_s = 0.0;            ///< duration of the run [s]
  std::size_t threads_used = 1;        ///< threads that evaluated the objective
  std::vector<PsoIterationRecord> history;  ///< one row per iteration
  bool completed = true;                    ///< false when PsoHooks::checkpoint stopped the run early

  /// Equality of everything but the wall times and the thread count (for reproducibility checks).
  [[nodiscard]] bool sameOutcome(const PsoResult& other) const;
};

/// The swarm right after a move, for inspection (tests, debugging). Valid during the call only.
struct PsoSwarmView {
  int iteration = 0;                          ///< t: the iteration whose evaluation preceded this move
  std::span<const PsoParticle> particles;     ///< the swarm after the move (fitness: of the previous
                                              ///< positions, after natural selection)
  std::span<const double> inertia;            ///< w used by each particle for this move
  double c1 = 0.0;                            ///< learning factors used for this move
  double c2 = 0.0;
  double f_min = 0.0;                         ///< current iteration's min and mean fitness (Eq. 27)
  double f_avg = 0.0;
  std::span<const double> global_best_position;
};

/// Everything a run needs to continue exactly where it was after a move (issue 13 item 6): resumed from it, runPso
/// gives bit for bit the result of the uninterrupted run, since the swarm is the only state besides the random
/// stream and the result so far. Taken after the move that follows iteration next_iteration - 1.
struct PsoCheckpoint {
  int next_iteration = 0;              ///< t of the next evaluation, in [1, T - 1]
  std::vector<PsoParticle> swarm;      ///< after the move (positions to evaluate next, velocities, personal bests)
  std::string random_state;            ///< the std::mt19937_64's state as its operator<< writes it
  PsoResult result;                    ///< so far: global best, evaluations, failures, history of t < next_iteration
  double elapsed_s = 0.0;              ///< wall time of the run so far (the resumed run's wall times continue it)
};

/// Optional callbacks, called on the calling thread. An exception thrown by one aborts the run and
/// propagates out of runPso (a way to stop a run early).
struct PsoHooks {
  /// After each iteration's reduction: iteration, global best so far, elapsed seconds (and the rest).
  std::function<void(const PsoIterationRecord&)> progress;
  /// After each move.
  std::function<void(const PsoSwarmView&)> inspect;
  /// When set, evaluates each iteration's swarm instead of runPso's own thread pool (PsoSettings::threads is
  /// then not used; PsoResult::threads_used is 1). The objective passed to runPso is then not called by it.
  PsoBatchEvaluator evaluate_batch;
  /// After each move (not after the last iteration, which has none): the state to continue from. Returning false
  /// stops the run there: runPso returns the result so far with PsoResult::completed false.
  std::function<bool(const PsoCheckpoint&)> checkpoint;
};

/// Runs one optimisation. Validates the settings and the bounds first (std::invalid_argument).
[[nodiscard]] PsoResult runPso(const PsoObjective& objective, const PsoBounds& bounds, const PsoSettings& settings,
                               const PsoHooks& hooks = {});

/// Continues a run from a checkpoint taken by PsoHooks::checkpoint with the same objective, bounds and settings
/// (the thread count may differ): the result is the uninterrupted run's, bit for bit, wall times aside. Throws
/// std::invalid_argument when the checkpoint does not fit the settings and bounds (swarm size, dimensions,
/// iteration, random state).
[[nodiscard]] PsoResult resumePso(const PsoObjective& objective, const PsoBounds& bounds, const PsoSettings& settings,
                                  const PsoCheckpoint& checkpoint, const PsoHooks& hooks = {});

}  // namespace lgsim
