// Particle swarm optimiser: the update laws alone (Eqs. 22, 23, 26, 27 of Xu et al. 2022, spec 7, 9
// and 10), then whole runs: convergence on test functions with known optima, bounds, reproducibility
// whatever the thread count, failing objectives, hooks, the thread pool and the seed study.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/tuning/pso.hpp"
#include "controller/tuning/pso_comparison.hpp"
#include "controller/tuning/thread_pool.hpp"

namespace lgsim {
namespace {

// ---- Test functions ----------------------------------------------------------------------------

/// Table 3's box with a velocity limit of 20 % of each range. Table 3's own limits (1 to 5 units per
/// iteration over ranges of 150 to 3950) cannot cross the box in 50 iterations (spec 10), so with them
/// no optimiser could be checked for convergence.
PsoBounds table3BoxWithWideVelocity() {
  PsoBounds b = adrcTable3Bounds();
  for (PsoDimension& d : b.dimensions) d.v_max = 0.2 * (d.upper - d.lower);
  return b;
}

/// An interior point of Table 3's box, away from the origin and from the centre.
const std::vector<double> kSphereOptimum{120.0, 40.0, 90.0, 700.0, 1500.0};

/// Sphere shifted to kSphereOptimum and scaled by each range: f = sum ((x_j - o_j) / range_j)^2, so
/// each coordinate weighs the same. Minimum 0 at the optimum.
double scaledSphere(const std::vector<double>& x) {
  const PsoBounds b = adrcTable3Bounds();
  double f = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double u = (x[j] - kSphereOptimum[j]) / (b[j].upper - b[j].lower);
    f += u * u;
  }
  return f;
}

/// Rastrigin: f = 10 n + sum (x_j^2 - 10 cos(2 pi x_j)), global minimum 0 at the origin, a local
/// minimum near every integer point with value about sum k_j^2.
double rastrigin(const std::vector<double>& x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (double v : x) f += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return f;
}

PsoBounds cube(std::size_t n, double lower, double upper, double v_max) {
  PsoBounds b;
  for (std::size_t j = 0; j < n; ++j) {
    std::string name = "x";
    name += std::to_string(j);
    b.dimensions.push_back({name, lower, upper, v_max});
  }
  return b;
}

PsoBounds rastriginBounds() { return cube(5, -5.12, 5.12, 0.2 * 10.24); }

PsoSettings settingsFor(PsoAlgorithm algorithm, int particles, int iterations, std::uint64_t seed) {
  PsoSettings s;
  s.algorithm = algorithm;
  s.particles = particles;
  s.iterations = iterations;
  s.seed = seed;
  return s;
}

PsoParticle particle(std::vector<double> x, std::vector<double> v, double f, std::vector<double> p, double fp) {
  return PsoParticle{std::move(x), std::move(v), f, std::move(p), fp};
}

constexpr PsoAlgorithm kBothAlgorithms[] = {PsoAlgorithm::Standard, PsoAlgorithm::Improved};

// ---- Bounds and settings -------------------------------------------------------------------------

TEST(PsoBounds, Table3IsTheDefaultAdrcBoxAndValidates) {
  const PsoBounds b = adrcTable3Bounds();
  ASSERT_EQ(b.size(), 5u);
  const std::vector<PsoDimension> table3{{"k1", 0.5, 300.0, 1.0},
                                         {"k2", 0.5, 300.0, 1.0},
                                         {"beta01", 50.0, 200.0, 2.0},
                                         {"beta02", 50.0, 1000.0, 5.0},
                                         {"beta03", 50.0, 4000.0, 5.0}};
  EXPECT_EQ(b.dimensions, table3);
  EXPECT_NO_THROW(b.validate());
}

TEST(PsoBounds, InvalidDimensionIsRejectedByName) {
  const auto messageOf = [](const PsoBounds& b) {
    try {
      b.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  PsoBounds b = adrcTable3Bounds();
  b.dimensions[2].upper = b.dimensions[2].lower;
  EXPECT_NE(messageOf(b).find("beta01"), std::string::npos);
  EXPECT_NE(messageOf(b).find("upper"), std::string::npos);
  b = adrcTable3Bounds();
  b.dimensions[4].v_max = 0.0;
  EXPECT_NE(messageOf(b).find("v_max"), std::string::npos);
  b = adrcTable3Bounds();
  b.dimensions[0].lower = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(messageOf(b).find("lower"), std::string::npos);
  EXPECT_NE(messageOf(PsoBounds{}).find("empty"), std::string::npos);
}

TEST(PsoSettings, DefaultsAreThePapersAndValidate) {
  const PsoSettings s;
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.particles, 50);
  EXPECT_EQ(s.iterations, 50);
  EXPECT_EQ(s.w_start, 0.9);
  EXPECT_EQ(s.w_end, 0.4);
  EXPECT_EQ(s.c1, 2.0);
  EXPECT_EQ(s.c2, 2.0);
  EXPECT_EQ(s.c_max, 2.2);
  EXPECT_EQ(s.c_min, 0.8);
  EXPECT_EQ(s.w_max, 0.9);
  EXPECT_EQ(s.w_min, 0.36);
  EXPECT_EQ(s.failure_penalty, 1e12);
}

TEST(PsoSettings, EachOutOfRangeFieldIsRejectedByName) {
  struct Case {
    const char* field;
    void (*spoil)(PsoSettings&);
  };
  const Case cases[] = {
      {"particles", [](PsoSettings& s) { s.particles = 1; }},
      {"iterations", [](PsoSettings& s) { s.iterations = 0; }},
      {"threads", [](PsoSettings& s) { s.threads = -1; }},
      {"w_start", [](PsoSettings& s) { s.w_start = 1.5; }},
      {"w_end", [](PsoSettings& s) { s.w_end = 0.95; }},  // above w_start
      {"c1", [](PsoSettings& s) { s.c1 = -0.1; }},
      {"c2", [](PsoSettings& s) { s.c2 = std::numeric_limits<double>::quiet_NaN(); }},
      {"c_max", [](PsoSettings& s) { s.c_max = 5.0; }},
      {"c_min", [](PsoSettings& s) { s.c_min = 2.5; }},  // above c_max
      {"w_max", [](PsoSettings& s) { s.w_max = -0.1; }},
      {"w_min", [](PsoSettings& s) { s.w_min = 0.95; }},  // above w_max
      {"failure_penalty", [](PsoSettings& s) { s.failure_penalty = std::numeric_limits<double>::infinity(); }},
  };
  for (const Case& c : cases) {
    PsoSettings s;
    c.spoil(s);
    try {
      s.validate();
      ADD_FAILURE() << c.field << ": no throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
}

TEST(PsoAlgorithmName, RoundTrips) {
  for (PsoAlgorithm a : kBothAlgorithms) {
    PsoAlgorithm parsed = a == PsoAlgorithm::Standard ? PsoAlgorithm::Improved : PsoAlgorithm::Standard;
    ASSERT_TRUE(findPsoAlgorithm(toString(a), parsed));
    EXPECT_EQ(parsed, a);
  }
  PsoAlgorithm unused{};
  EXPECT_FALSE(findPsoAlgorithm("genetic", unused));
}

// ---- The laws alone ------------------------------------------------------------------------------

TEST(PsoLaws, LinearInertiaRunsFromWStartToWEnd) {  // Eq. 23
  const int t_max = 48;
  EXPECT_DOUBLE_EQ(pso::linearInertia(0, t_max, 0.9, 0.4), 0.9);
  EXPECT_DOUBLE_EQ(pso::linearInertia(t_max, t_max, 0.9, 0.4), 0.4);
  EXPECT_DOUBLE_EQ(pso::linearInertia(t_max / 2, t_max, 0.9, 0.4), 0.65);
  for (int t = 1; t <= t_max; ++t) {
    EXPECT_LT(pso::linearInertia(t, t_max, 0.9, 0.4), pso::linearInertia(t - 1, t_max, 0.9, 0.4));
  }
  EXPECT_DOUBLE_EQ(pso::linearInertia(t_max + 5, t_max, 0.9, 0.4), 0.4);  // clamped
  EXPECT_DOUBLE_EQ(pso::linearInertia(0, 0, 0.9, 0.4), 0.9);              // no schedule
}

TEST(PsoLaws, SynchronousLearningFactorRunsFromCMaxToCMin) {  // Eq. 26
  const int t_max = 48;
  EXPECT_DOUBLE_EQ(pso::synchronousLearningFactor(0, t_max, 2.2, 0.8), 2.2);
  EXPECT_DOUBLE_EQ(pso::synchronousLearningFactor(t_max, t_max, 2.2, 0.8), 0.8);
  EXPECT_DOUBLE_EQ(pso::synchronousLearningFactor(t_max / 2, t_max, 2.2, 0.8), 1.5);
  for (int t = 1; t <= t_max; ++t) {
    EXPECT_LT(pso::synchronousLearningFactor(t, t_max, 2.2, 0.8),
              pso::synchronousLearningFactor(t - 1, t_max, 2.2, 0.8));
  }
}

TEST(PsoLaws, AdaptiveInertiaIsSignCorrectedEq27) {
  const double w_min = 0.36, w_max = 0.9;
  // The best particle gets w_min, the mean and anything worse w_max, linear in between.
  EXPECT_DOUBLE_EQ(pso::adaptiveInertia(1.0, 1.0, 3.0, w_min, w_max), w_min);
  EXPECT_DOUBLE_EQ(pso::adaptiveInertia(3.0, 1.0, 3.0, w_min, w_max), w_max);
  EXPECT_DOUBLE_EQ(pso::adaptiveInertia(2.0, 1.0, 3.0, w_min, w_max), 0.5 * (w_min + w_max));
  EXPECT_DOUBLE_EQ(pso::adaptiveInertia(7.0, 1.0, 3.0, w_min, w_max), w_max);
  // A swarm of equal fitness: w_min.
  EXPECT_DOUBLE_EQ(pso::adaptiveInertia(2.0, 2.0, 2.0, w_min, w_max), w_min);
  // The printed minus sign (spec 9) would give w < w_min for f > f_min: the corrected law increases
  // with f, so a worse particle keeps more of its momentum.
  EXPECT_GT(pso::adaptiveInertia(1.5, 1.0, 3.0, w_min, w_max), w_min);
}

TEST(PsoLaws, AdaptiveInertiaStaysInRangeForAnyFitness) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int k = 0; k < 10000; ++k) {
    const double a = u(engine), b = u(engine), c = u(engine);
    const double f_min = std::min({a, b, c});
    const double f_avg = std::max(std::min(a, b), std::min(std::max(a, b), c));  // the median
    const double w = pso::adaptiveInertia(a, f_min, f_avg, 0.36, 0.9);
    ASSERT_GE(w, 0.36);
    ASSERT_LE(w, 0.9);
  }
}

TEST(PsoLaws, VelocityUpdateIsEq22WithTheCognitiveTermTowardsThePersonalBest) {
  const PsoBounds b = cube(2, -100.0, 100.0, 50.0);
  PsoParticle p = particle({1.0, -2.0}, {0.5, 3.0}, 0.0, {4.0, 0.0}, 0.0);
  const std::vector<double> g{-1.0, 6.0}, r1{0.25, 0.5}, r2{0.75, 1.0};
  const double w = 0.7, c1 = 1.5, c2 = 2.0;
  pso::updateVelocity(p, g, w, c1, c2, r1, r2, b);
  // Written out by hand: w V + c1 r1 (P - X) + c2 r2 (G - X).
  EXPECT_DOUBLE_EQ(p.velocity[0], 0.7 * 0.5 + 1.5 * 0.25 * (4.0 - 1.0) + 2.0 * 0.75 * (-1.0 - 1.0));
  EXPECT_DOUBLE_EQ(p.velocity[1], 0.7 * 3.0 + 1.5 * 0.5 * (0.0 + 2.0) + 2.0 * 1.0 * (6.0 + 2.0));
  EXPECT_EQ(p.position, (std::vector<double>{1.0, -2.0}));  // the velocity update does not move
}

TEST(PsoLaws, VelocityIsClippedToVMax) {
  const PsoBounds b{{{"a", -100.0, 100.0, 1.0}, {"b", -100.0, 100.0, 2.0}}};
  PsoParticle p = particle({0.0, 0.0}, {0.0, 0.0}, 0.0, {90.0, -90.0}, 0.0);
  const std::vector<double> g{90.0, -90.0}, r{1.0, 1.0};
  pso::updateVelocity(p, g, 0.9, 2.0, 2.0, r, r, b);
  EXPECT_EQ(p.velocity, (std::vector<double>{1.0, -2.0}));
}

TEST(PsoLaws, MoveClipsToBoundsAndStopsTheClippedCoordinates) {
  const PsoBounds b = cube(3, 0.0, 10.0, 5.0);
  PsoParticle p = particle({9.0, 1.0, 5.0}, {3.0, -4.0, 2.0}, 0.0, {0.0, 0.0, 0.0}, 0.0);
  pso::moveWithinBounds(p, b);
  EXPECT_EQ(p.position, (std::vector<double>{10.0, 0.0, 7.0}));
  EXPECT_EQ(p.velocity, (std::vector<double>{0.0, 0.0, 2.0}));  // only the free coordinate keeps moving
}

TEST(PsoLaws, PersonalBestOnlyImprovesStrictly) {
  PsoParticle p = particle({1.0}, {0.0}, 5.0, {0.0}, 3.0);
  pso::updatePersonalBest(p);
  EXPECT_EQ(p.best_position, std::vector<double>{0.0});
  p.fitness = 3.0;  // a tie keeps the older best
  pso::updatePersonalBest(p);
  EXPECT_EQ(p.best_position, std::vector<double>{0.0});
  p.fitness = 2.0;
  pso::updatePersonalBest(p);
  EXPECT_EQ(p.best_position, std::vector<double>{1.0});
  EXPECT_EQ(p.best_fitness, 2.0);
}

TEST(PsoLaws, NaturalSelectionCopiesTheBetterHalfAndKeepsPersonalBests) {
  // Fitness 3, 1, 4, 1, 5: stable ranking 1, 3, 0, 2, 4 (the tie between 1 and 3 keeps index order).
  std::vector<PsoParticle> swarm;
  const double fitness[] = {3.0, 1.0, 4.0, 1.0, 5.0};
  for (int i = 0; i < 5; ++i) {
    const double x = 10.0 * i;
    swarm.push_back(particle({x, x + 1}, {0.1 * i, -0.1 * i}, fitness[i], {-x, -x - 1}, fitness[i] - 0.5));
  }
  const std::vector<PsoParticle> before = swarm;
  pso::naturalSelection(swarm);

  const auto expectCopied = [&](int worse, int better) {
    EXPECT_EQ(swarm[worse].position, before[better].position) << worse;
    EXPECT_EQ(swarm[worse].velocity, before[better].velocity) << worse;
    EXPECT_EQ(swarm[worse].fitness, before[better].fitness) << worse;
  };
  expectCopied(4, 1);  // the worst takes the best
  expectCopied(2, 3);  // the second worst takes the second best
  for (int i : {0, 1, 3}) EXPECT_EQ(swarm[i], before[i]) << i;  // better half and middle untouched
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(swarm[i].best_position, before[i].best_position) << i;
    EXPECT_EQ(swarm[i].best_fitness, before[i].best_fitness) << i;
  }
}

TEST(PsoLaws, NaturalSelectionOfTwoAndOfEqualFitness) {
  std::vector<PsoParticle> two{particle({1.0}, {1.0}, 9.0, {1.0}, 9.0), particle({2.0}, {2.0}, 4.0, {2.0}, 4.0)};
  pso::naturalSelection(two);
  EXPECT_EQ(two[0].position, std::vector<double>{2.0});
  EXPECT_EQ(two[0].best_position, std::vector<double>{1.0});
  EXPECT_EQ(two[1].position, std::vector<double>{2.0});

  // All equal: the stable ranking is the index order, so the last half takes the first half.
  std::vector<PsoParticle> flat;
  for (int i = 0; i < 4; ++i) flat.push_back(particle({double(i)}, {0.0}, 1.0, {double(i)}, 1.0));
  pso::naturalSelection(flat);
  EXPECT_EQ(flat[3].position, std::vector<double>{0.0});
  EXPECT_EQ(flat[2].position, std::vector<double>{1.0});
}

// ---- Whole runs ----------------------------------------------------------------------------------

TEST(PsoRun, BookkeepingIsConsistent) {
  for (PsoAlgorithm a : kBothAlgorithms) {
    const PsoSettings s = settingsFor(a, 12, 15, 3);
    int moves = 0;
    PsoHooks hooks;
    hooks.inspect = [&](const PsoSwarmView& view) { EXPECT_EQ(view.iteration, moves++); };
    const PsoResult r = runPso(rastrigin, rastriginBounds(), s, hooks);
    EXPECT_EQ(moves, s.iterations - 1);
    EXPECT_EQ(r.evaluations, 12u * 15u);
    EXPECT_EQ(r.failed_evaluations, 0u);
    EXPECT_TRUE(r.first_failure.empty());
    ASSERT_EQ(r.history.size(), 15u);
    // The reported best is what the objective says of the reported position.
    EXPECT_EQ(r.best_fitness, rastrigin(r.best_position));
    EXPECT_EQ(r.history.back().global_best, r.best_fitness);
    for (std::size_t t = 0; t < r.history.size(); ++t) {
      const PsoIterationRecord& h = r.history[t];
      EXPECT_EQ(h.iteration, static_cast<int>(t));
      EXPECT_LE(h.swarm_best, h.swarm_mean);
      EXPECT_LE(h.swarm_mean, h.swarm_worst);
      EXPECT_LE(h.global_best, h.swarm_best);
      if (t > 0) {
        EXPECT_LE(h.global_best, r.history[t - 1].global_best);
        EXPECT_GE(h.wall_time_s, r.history[t - 1].wall_time_s);
      }
    }
    EXPECT_EQ(r.history.front().global_best, r.history.front().swarm_best);
  }
}

// A refinement (lgsim tune --refine-around) seeds the point it refines as particle 0. The global best can then
// never be worse than that point, and only that particle's start differs: the random stream is unchanged, so every
// other particle's initial draw (seen at the first evaluation) is the unseeded run's.
TEST(PsoRun, ASeededPositionIsEvaluatedFirstAndLeavesTheOtherDrawsAlone) {
  const PsoBounds bounds = rastriginBounds();
  PsoSettings plain = settingsFor(PsoAlgorithm::Improved, 8, 1, 5);
  PsoSettings seeded = plain;
  const std::vector<double> origin(5, 0.0);  // Rastrigin's global minimum, f = 0
  seeded.seeded_positions = {origin};
  std::vector<std::vector<double>> seen_plain, seen_seeded;
  const auto recorder = [](std::vector<std::vector<double>>& seen) {
    return [&seen](const std::vector<double>& x) {
      static std::mutex m;
      const std::lock_guard<std::mutex> lock(m);
      seen.push_back(x);
      return rastrigin(x);
    };
  };
  plain.threads = seeded.threads = 1;  // evaluation order = particle order
  const PsoResult a = runPso(recorder(seen_plain), bounds, plain);
  const PsoResult b = runPso(recorder(seen_seeded), bounds, seeded);
  ASSERT_EQ(seen_plain.size(), 8u);
  ASSERT_EQ(seen_seeded.size(), 8u);
  EXPECT_EQ(seen_seeded[0], origin);
  EXPECT_NE(seen_plain[0], origin);
  for (std::size_t i = 1; i < 8; ++i) EXPECT_EQ(seen_seeded[i], seen_plain[i]) << "particle " << i;
  EXPECT_EQ(b.best_fitness, 0.0);
  EXPECT_GT(a.best_fitness, 0.0);
  // The seed's first evaluation is kept in the result (a refinement reports it without running it again).
  EXPECT_TRUE(a.seeded_evaluations.empty());
  ASSERT_EQ(b.seeded_evaluations.size(), 1u);
  EXPECT_EQ(b.seeded_evaluations[0].fitness, 0.0);
  EXPECT_FALSE(b.seeded_evaluations[0].failed);
  // A seed whose evaluation throws is kept as that failure, with the penalty as its fitness.
  const PsoObjective throws_at_origin = [&origin](const std::vector<double>& x) {
    if (x == origin) throw std::runtime_error("no fitness at the origin");
    return rastrigin(x);
  };
  const PsoResult c = runPso(throws_at_origin, bounds, seeded);
  ASSERT_EQ(c.seeded_evaluations.size(), 1u);
  EXPECT_TRUE(c.seeded_evaluations[0].failed);
  EXPECT_EQ(c.seeded_evaluations[0].fitness, seeded.failure_penalty);
  EXPECT_EQ(c.seeded_evaluations[0].failure, "exception: no fitness at the origin");
  // The seed replaces a draw without skipping or adding one: after the first move both streams are in the same
  // state (the seeded particle's velocity was drawn as usual).
  std::string state_plain, state_seeded;
  const auto stateAfterFirstMove = [&](PsoSettings st, std::string& state) {
    st.iterations = 2;
    PsoHooks hooks;
    hooks.checkpoint = [&state](const PsoCheckpoint& c) {
      if (state.empty()) state = c.random_state;
      return true;
    };
    (void)runPso(rastrigin, bounds, st, hooks);
  };
  stateAfterFirstMove(plain, state_plain);
  stateAfterFirstMove(seeded, state_seeded);
  ASSERT_FALSE(state_plain.empty());
  EXPECT_EQ(state_seeded, state_plain);

  PsoSettings outside = plain;
  outside.seeded_positions = {std::vector<double>(5, 6.0)};  // beyond 5.12
  EXPECT_THROW((void)runPso(rastrigin, bounds, outside), std::invalid_argument);
  PsoSettings too_many = plain;
  too_many.seeded_positions.assign(9, origin);
  EXPECT_THROW((void)runPso(rastrigin, bounds, too_many), std::invalid_argument);
}

// Tolerance: f is the squared distance to the optimum in units of each coordinate's range, so 1e-6
// puts every coordinate within 1e-3 of its range of the optimum. Random search with the same budget
// (5000 samples) does no better than 1e-3 (best of 200 repetitions: 3e-3), while over 200 seeds the
// worst run of either PSO stays below 2e-8: a swarm that does not converge fails by orders of magnitude.
TEST(PsoRun, BothAlgorithmsFindTheShiftedSphereOptimum) {
  const PsoBounds bounds = table3BoxWithWideVelocity();
  for (PsoAlgorithm a : kBothAlgorithms) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const PsoResult r = runPso(scaledSphere, bounds, settingsFor(a, 50, 100, seed));
      EXPECT_LT(r.best_fitness, 1e-6) << toString(a) << " seed " << seed;
      for (std::size_t j = 0; j < bounds.size(); ++j) {
        EXPECT_NEAR(r.best_position[j], kSphereOptimum[j], 1e-3 * (bounds[j].upper - bounds[j].lower))
            << toString(a) << " seed " << seed << " coordinate " << j;
      }
    }
  }
}

// Rastrigin's local minima sit near the integer points with values about sum k_j^2, so f < 4.5 means
// the swarm ended in the global basin or in one of the few basins next to it. With 10000 evaluations
// (50 particles, 200 iterations) the worst of 200 seeds was 2.99 (standard) and 1.99 (improved); random
// search with the same budget never got below 5.6 in 200 repetitions (median 17).
TEST(PsoRun, BothAlgorithmsReachTheLowBasinsOfRastrigin) {
  for (PsoAlgorithm a : kBothAlgorithms) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const PsoResult r = runPso(rastrigin, rastriginBounds(), settingsFor(a, 50, 200, seed));
      EXPECT_LT(r.best_fitness, 4.5) << toString(a) << " seed " << seed;
    }
  }
}

TEST(PsoRun, ImprovedInertiaStaysInRangeAndTheBestParticleGetsWMin) {
  PsoSettings s = settingsFor(PsoAlgorithm::Improved, 20, 30, 11);
  int moves = 0;
  PsoHooks hooks;
  hooks.inspect = [&](const PsoSwarmView& view) {
    ASSERT_EQ(view.inertia.size(), 20u);
    for (double w : view.inertia) {
      EXPECT_GE(w, s.w_min);
      EXPECT_LE(w, s.w_max);
    }
    // The particle at f_min has ratio 0 in Eq. 27.
    EXPECT_EQ(*std::min_element(view.inertia.begin(), view.inertia.end()), s.w_min);
    // Eq. 26: synchronous and on schedule over the T - 1 moves.
    EXPECT_EQ(view.c1, view.c2);
    EXPECT_DOUBLE_EQ(view.c1, pso::synchronousLearningFactor(view.iteration, s.iterations - 2, s.c_max, s.c_min));
    if (view.iteration == 0) {
      EXPECT_DOUBLE_EQ(view.c1, 2.2);
    }
    if (view.iteration == s.iterations - 2) {
      EXPECT_DOUBLE_EQ(view.c1, 0.8);
    }
    ++moves;
  };
  (void)runPso(rastrigin, rastriginBounds(), s, hooks);
  EXPECT_EQ(moves, s.iterations - 1);
}

TEST(PsoRun, StandardInertiaFallsLinearlyFrom09To04WithConstantLearningFactors) {
  const PsoSettings s = settingsFor(PsoAlgorithm::Standard, 10, 20, 5);
  std::vector<double> schedule;
  PsoHooks hooks;
  hooks.inspect = [&](const PsoSwarmView& view) {
    for (double w : view.inertia) EXPECT_EQ(w, view.inertia.front());  // one weight for the swarm
    EXPECT_EQ(view.c1, 2.0);
    EXPECT_EQ(view.c2, 2.0);
    schedule.push_back(view.inertia.front());
  };
  (void)runPso(rastrigin, rastriginBounds(), s, hooks);
  ASSERT_EQ(schedule.size(), 19u);
  EXPECT_DOUBLE_EQ(schedule.front(), 0.9);
  EXPECT_DOUBLE_EQ(schedule.back(), 0.4);
  for (std::size_t k = 1; k < schedule.size(); ++k) {
    EXPECT_NEAR(schedule[k - 1] - schedule[k], 0.5 / 18.0, 1e-12);
  }
}

// The objective's optimum lies beyond the upper corner of Table 3's box, so the swarm presses against
// the bounds all run long: every evaluated position must be inside them and every velocity within its
// limit, with Table 3's own velocity limits and on 2 threads.
TEST(PsoRun, PositionsNeverLeaveTheBoundsAndVelocitiesNeverExceedVMax) {
  const PsoBounds bounds = adrcTable3Bounds();
  for (PsoAlgorithm a : kBothAlgorithms) {
    std::atomic<int> outside{0};
    const PsoObjective beyondTheCorner = [&](const std::vector<double>& x) {
      double f = 0.0;
      for (std::size_t j = 0; j < x.size(); ++j) {
        if (!(x[j] >= bounds[j].lower && x[j] <= bounds[j].upper)) ++outside;
        const double u = (x[j] - 1.2 * bounds[j].upper) / (bounds[j].upper - bounds[j].lower);
        f += u * u;
      }
      return f;
    };
    PsoSettings s = settingsFor(a, 30, 50, 21);
    s.threads = 2;
    int on_upper_bound = 0;
    PsoHooks hooks;
    hooks.inspect = [&](const PsoSwarmView& view) {
      for (const PsoParticle& p : view.particles) {
        for (std::size_t j = 0; j < bounds.size(); ++j) {
          ASSERT_GE(p.position[j], bounds[j].lower);
          ASSERT_LE(p.position[j], bounds[j].upper);
          ASSERT_LE(std::abs(p.velocity[j]), bounds[j].v_max);
          if (p.position[j] == bounds[j].upper) ++on_upper_bound;
        }
      }
    };
    (void)runPso(beyondTheCorner, bounds, s, hooks);
    EXPECT_EQ(outside.load(), 0) << toString(a);
    // Clipping was exercised: a uniform draw or an unclipped step lands exactly on a bound with
    // probability zero, so coordinates sitting on the upper bound were put there by the clip.
    EXPECT_GT(on_upper_bound, 0) << toString(a);
  }
}

TEST(PsoRun, AConstrainedOptimumAtACornerIsReachedExactly) {
  const PsoBounds bounds = cube(4, -1.0, 1.0, 0.4);
  const PsoObjective pullUpRight = [](const std::vector<double>& x) {
    double f = 0.0;
    for (double v : x) f += (v - 3.0) * (v - 3.0);
    return f;
  };
  for (PsoAlgorithm a : kBothAlgorithms) {
    const PsoResult r = runPso(pullUpRight, bounds, settingsFor(a, 20, 40, 2));
    EXPECT_EQ(r.best_position, std::vector<double>(4, 1.0)) << toString(a);
  }
}

// Rastrigin with failing regions and a little busy work, so that the threads interleave.
double failingRastrigin(const std::vector<double>& x) {
  if (x[0] > 4.0) throw std::runtime_error("diverged");
  if (x[1] < -4.5) return std::numeric_limits<double>::quiet_NaN();
  if (x[2] > 4.8) return std::numeric_limits<double>::infinity();
  double spin = 0.0;
  for (int k = 0; k < 2000; ++k) spin += std::sin(k * x[3]);
  return rastrigin(x) + 0.0 * spin;
}

TEST(PsoRun, SameSeedGivesBitIdenticalResultsWhateverTheThreadCount) {
  for (PsoAlgorithm a : kBothAlgorithms) {
    PsoSettings s = settingsFor(a, 23, 25, 99);  // a swarm size that does not divide among the threads
    s.threads = 1;
    const PsoResult one = runPso(failingRastrigin, rastriginBounds(), s);
    ASSERT_GT(one.failed_evaluations, 0u);  // the failure path is part of what must be reproducible
    for (int threads : {2, 4, 0}) {
      s.threads = threads;
      const PsoResult many = runPso(failingRastrigin, rastriginBounds(), s);
      EXPECT_TRUE(one.sameOutcome(many)) << toString(a) << " threads " << threads;
      EXPECT_EQ(one.best_position, many.best_position);
      EXPECT_EQ(one.best_fitness, many.best_fitness);
      if (threads > 0) {
        EXPECT_EQ(many.threads_used, static_cast<std::size_t>(threads));
      }
    }
    s.seed = 100;
    s.threads = 2;
    EXPECT_FALSE(one.sameOutcome(runPso(failingRastrigin, rastriginBounds(), s))) << "the seed must matter";
  }
}

TEST(PsoRun, FailingEvaluationsArePenalisedAndCounted) {
  for (PsoAlgorithm a : kBothAlgorithms) {
    std::atomic<std::size_t> calls{0}, failures{0};
    const PsoObjective counted = [&](const std::vector<double>& x) {
      ++calls;
      if (x[0] > 4.0 || x[1] < -4.5 || x[2] > 4.8) ++failures;
      return failingRastrigin(x);
    };
    PsoSettings s = settingsFor(a, 20, 30, 4);
    s.threads = 2;
    const PsoResult r = runPso(counted, rastriginBounds(), s);
    EXPECT_EQ(r.evaluations, calls.load());
    EXPECT_GT(r.failed_evaluations, 0u);
    EXPECT_EQ(r.failed_evaluations, failures.load());
    EXPECT_TRUE(std::isfinite(r.best_fitness));
    EXPECT_LT(r.best_fitness, s.failure_penalty);
    EXPECT_EQ(r.best_fitness, rastrigin(r.best_position));
    EXPECT_FALSE(r.first_failure.empty());
    std::size_t per_iteration = 0;
    for (const PsoIterationRecord& h : r.history) {
      EXPECT_TRUE(std::isfinite(h.swarm_mean) && std::isfinite(h.swarm_worst) && std::isfinite(h.global_best));
      EXPECT_LE(h.swarm_worst, s.failure_penalty);
      per_iteration += h.failed_evaluations;
    }
    EXPECT_EQ(per_iteration, r.failed_evaluations);
  }
}

TEST(PsoRun, AnObjectiveThatAlwaysFailsGivesThePenaltyNotNaN) {
  const PsoObjective alwaysThrows = [](const std::vector<double>&) -> double { throw std::runtime_error("no run"); };
  PsoSettings s = settingsFor(PsoAlgorithm::Improved, 8, 6, 1);
  s.failure_penalty = 1e9;
  s.threads = 2;
  const PsoResult r = runPso(alwaysThrows, rastriginBounds(), s);
  EXPECT_EQ(r.best_fitness, 1e9);
  EXPECT_EQ(r.failed_evaluations, r.evaluations);
  EXPECT_NE(r.first_failure.find("no run"), std::string::npos);
  EXPECT_NE(r.first_failure.find("iteration 0, particle 0"), std::string::npos);
  ASSERT_EQ(r.best_position.size(), 5u);
  for (double x : r.best_position) EXPECT_TRUE(x >= -5.12 && x <= 5.12);
}

// A failure carries its kind and the objective's own message beside the wording of first_failure, so that a caller
// (lgsim tune's refinement summary) reports a throw's message without taking the wording apart: on the swarm's
// own pool, and when a batch evaluator hands back a non-finite fitness it did not flag.
TEST(PsoRun, AFailedEvaluationCarriesItsKindAndTheObjectivesOwnMessage) {
  const PsoObjective objective = [](const std::vector<double>& x) -> double {
    if (x[0] == 0.0) throw std::runtime_error("no run here");
    if (x[0] == 1.0) return std::numeric_limits<double>::quiet_NaN();
    if (x[0] == 2.0) throw 42;  // not a std::exception
    return x[0];
  };
  const std::vector<std::vector<double>> positions = {{0.0}, {1.0}, {2.0}, {3.0}};
  ThreadPool pool(2);
  std::vector<PsoEvaluation> out(positions.size());
  evaluatePsoPositions(pool, objective, positions, {0, 1, 2, 3}, out);
  EXPECT_TRUE(out[0].failed);
  EXPECT_EQ(out[0].failure_kind, PsoFailureKind::Exception);
  EXPECT_EQ(out[0].failure_message, "no run here");
  EXPECT_EQ(out[0].failure, "exception: no run here");
  EXPECT_TRUE(out[1].failed);
  EXPECT_EQ(out[1].failure_kind, PsoFailureKind::NonFiniteFitness);
  EXPECT_EQ(out[1].failure_message, "");
  EXPECT_EQ(out[1].failure.rfind("non-finite fitness ", 0), 0u) << out[1].failure;
  EXPECT_TRUE(out[2].failed);
  EXPECT_EQ(out[2].failure_kind, PsoFailureKind::Exception);
  EXPECT_EQ(out[2].failure_message, "exception of unknown type");
  EXPECT_FALSE(out[3].failed);
  EXPECT_EQ(out[3].failure_kind, PsoFailureKind::None);
  EXPECT_EQ(out[3].fitness, 3.0);

  PsoSettings s = settingsFor(PsoAlgorithm::Improved, 4, 1, 1);
  s.seeded_positions = {std::vector<double>(5, 0.0)};
  PsoHooks hooks;
  hooks.evaluate_batch = [](const std::vector<std::vector<double>>& batch) {
    std::vector<PsoEvaluation> unflagged(batch.size());
    for (PsoEvaluation& e : unflagged) e.fitness = std::numeric_limits<double>::infinity();
    return unflagged;
  };
  const PsoResult r = runPso(rastrigin, rastriginBounds(), s, hooks);
  ASSERT_EQ(r.seeded_evaluations.size(), 1u);
  EXPECT_TRUE(r.seeded_evaluations[0].failed);
  EXPECT_EQ(r.seeded_evaluations[0].failure_kind, PsoFailureKind::NonFiniteFitness);
  EXPECT_EQ(r.seeded_evaluations[0].fitness, s.failure_penalty);
}

TEST(PsoRun, ProgressIsReportedAfterEachIteration) {
  const PsoSettings s = settingsFor(PsoAlgorithm::Standard, 10, 12, 8);
  std::vector<PsoIterationRecord> seen;
  PsoHooks hooks;
  hooks.progress = [&](const PsoIterationRecord& rec) { seen.push_back(rec); };
  const PsoResult r = runPso(rastrigin, rastriginBounds(), s, hooks);
  ASSERT_EQ(seen.size(), r.history.size());
  for (std::size_t t = 0; t < seen.size(); ++t) {
    EXPECT_EQ(seen[t].iteration, static_cast<int>(t));
    EXPECT_TRUE(seen[t].sameOutcome(r.history[t]));
    EXPECT_GE(seen[t].wall_time_s, 0.0);
  }
  EXPECT_LE(seen.back().wall_time_s, r.wall_time_s);
}

TEST(PsoRun, AHookThatThrowsStopsTheRun) {
  PsoHooks hooks;
  hooks.progress = [](const PsoIterationRecord& rec) {
    if (rec.iteration == 3) throw std::runtime_error("stop requested");
  };
  EXPECT_THROW((void)runPso(rastrigin, rastriginBounds(), settingsFor(PsoAlgorithm::Improved, 10, 20, 1), hooks),
               std::runtime_error);
}

// Checkpoint and resume (issue 13 item 6): a run stopped after any move and continued from its checkpoint ends
// exactly where the uninterrupted run ends. A checkpoint that left out any part of the state (the velocities,
// the personal bests, the random stream's position, the natural selection's fitness values) would change the
// later moves and with them the result.
TEST(PsoRun, AResumedRunGivesTheUninterruptedResultBitForBit) {
  for (PsoAlgorithm a : kBothAlgorithms) {
    const PsoSettings s = settingsFor(a, 9, 8, 11);
    const PsoResult whole = runPso(rastrigin, rastriginBounds(), s);
    for (int stop_after : {1, 4, 7}) {
      PsoCheckpoint saved;
      PsoHooks stop;
      stop.checkpoint = [&](const PsoCheckpoint& c) {
        saved = c;
        return c.next_iteration < stop_after;
      };
      const PsoResult part = runPso(rastrigin, rastriginBounds(), s, stop);
      ASSERT_FALSE(part.completed);
      ASSERT_EQ(saved.next_iteration, stop_after);
      EXPECT_EQ(part.history.size(), static_cast<std::size_t>(stop_after));
      PsoSettings on_two = s;
      on_two.threads = 2;  // the thread count may change on resume
      const PsoResult resumed = resumePso(rastrigin, rastriginBounds(), on_two, saved);
      EXPECT_TRUE(resumed.completed);
      EXPECT_TRUE(resumed.sameOutcome(whole)) << toString(a) << " stopped after " << stop_after;
      EXPECT_EQ(resumed.best_position, whole.best_position);
      EXPECT_GE(resumed.wall_time_s, saved.elapsed_s);  // the clock continues
    }
  }
}

TEST(PsoRun, ACheckpointThatDoesNotFitIsRejected) {
  const PsoSettings s = settingsFor(PsoAlgorithm::Improved, 6, 5, 2);
  PsoCheckpoint saved;
  PsoHooks stop;
  stop.checkpoint = [&](const PsoCheckpoint& c) {
    saved = c;
    return false;
  };
  (void)runPso(rastrigin, rastriginBounds(), s, stop);
  PsoSettings bigger = s;
  bigger.particles = 7;
  EXPECT_THROW((void)resumePso(rastrigin, rastriginBounds(), bigger, saved), std::invalid_argument);
  PsoCheckpoint bad_state = saved;
  bad_state.random_state = "not a state";
  EXPECT_THROW((void)resumePso(rastrigin, rastriginBounds(), s, bad_state), std::invalid_argument);
  EXPECT_THROW((void)resumePso(rastrigin, cube(4, -1.0, 1.0, 0.5), s, saved), std::invalid_argument);
  PsoSettings shorter = s;
  shorter.iterations = 1;
  EXPECT_THROW((void)resumePso(rastrigin, rastriginBounds(), shorter, saved), std::invalid_argument);
}

TEST(PsoRun, InvalidInputsAreRejectedBeforeAnyEvaluation) {
  int calls = 0;
  const PsoObjective counting = [&](const std::vector<double>& x) {
    ++calls;
    return rastrigin(x);
  };
  PsoSettings s;
  s.particles = 0;
  EXPECT_THROW((void)runPso(counting, rastriginBounds(), s), std::invalid_argument);
  EXPECT_THROW((void)runPso(counting, PsoBounds{}, PsoSettings{}), std::invalid_argument);
  EXPECT_THROW((void)runPso(PsoObjective{}, rastriginBounds(), PsoSettings{}), std::invalid_argument);
  EXPECT_EQ(calls, 0);
}

// ---- Thread pool ---------------------------------------------------------------------------------

TEST(ThreadPool, RunsEveryIndexExactlyOnceLoopAfterLoop) {
  for (std::size_t threads : {1u, 2u, 4u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threadCount(), threads);
    for (std::size_t count : {0u, 1u, 3u, 97u}) {
      for (int repeat = 0; repeat < 20; ++repeat) {
        std::vector<std::atomic<int>> hits(count);
        pool.parallelFor(count, [&](std::size_t i) { ++hits[i]; });
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << threads << " " << count << " " << i;
      }
    }
  }
}

TEST(ThreadPool, AnExceptionIsRethrownAfterTheOtherTasksAndThePoolStaysUsable) {
  ThreadPool pool(3);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.parallelFor(50,
                                [&](std::size_t i) {
                                  ++ran;
                                  if (i == 7) throw std::runtime_error("task 7");
                                }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 50);
  std::atomic<int> again{0};
  pool.parallelFor(10, [&](std::size_t) { ++again; });
  EXPECT_EQ(again.load(), 10);
}

// ---- Seed study (Figure 8) -----------------------------------------------------------------------

PsoResult resultWithCurve(std::vector<double> global_best) {
  PsoResult r;
  for (std::size_t t = 0; t < global_best.size(); ++t) {
    PsoIterationRecord rec;
    rec.iteration = static_cast<int>(t);
    rec.global_best = global_best[t];
    r.history.push_back(rec);
  }
  return r;
}

TEST(PsoSeedStudy, BandIsMeanSampleStdMinAndMaxPerIteration) {
  const std::vector<PsoResult> runs{resultWithCurve({4.0, 2.0}), resultWithCurve({2.0, 0.0}),
                                    resultWithCurve({3.0, 1.0})};
  const PsoConvergenceBand band = summariseGlobalBest(runs);
  EXPECT_EQ(band.mean, (std::vector<double>{3.0, 1.0}));
  EXPECT_EQ(band.std_dev, (std::vector<double>{1.0, 1.0}));  // sqrt((1 + 1 + 0) / (3 - 1))
  EXPECT_EQ(band.min, (std::vector<double>{2.0, 0.0}));
  EXPECT_EQ(band.max, (std::vector<double>{4.0, 2.0}));
  EXPECT_EQ(summariseGlobalBest(std::vector<PsoResult>{runs[0]}).std_dev, (std::vector<double>{0.0, 0.0}));
  EXPECT_THROW((void)summariseGlobalBest(std::vector<PsoResult>{}), std::invalid_argument);
  EXPECT_THROW((void)summariseGlobalBest(std::vector<PsoResult>{runs[0], resultWithCurve({1.0})}),
               std::invalid_argument);
}

TEST(PsoSeedStudy, ComparisonRunsBothAlgorithmsOnTheSameSeeds) {
  const std::vector<std::uint64_t> seeds{5, 6, 7};
  PsoSettings s = settingsFor(PsoAlgorithm::Standard, 15, 20, 0);
  s.threads = 2;
  const PsoBounds bounds = table3BoxWithWideVelocity();
  const PsoAlgorithmComparison c = comparePsoAlgorithms(scaledSphere, bounds, s, seeds);
  for (const PsoSeedStudy* study : {&c.standard, &c.improved}) {
    EXPECT_EQ(study->seeds, seeds);
    ASSERT_EQ(study->runs.size(), seeds.size());
    ASSERT_EQ(study->global_best.mean.size(), 20u);
    PsoSettings one = s;
    one.algorithm = study->algorithm;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      one.seed = seeds[k];
      EXPECT_TRUE(study->runs[k].sameOutcome(runPso(scaledSphere, bounds, one)));
    }
    for (std::size_t t = 0; t < 20; ++t) {
      EXPECT_LE(study->global_best.min[t], study->global_best.mean[t]);
      EXPECT_LE(study->global_best.mean[t], study->global_best.max[t]);
      EXPECT_GE(study->global_best.std_dev[t], 0.0);
      if (t > 0) {
        EXPECT_LE(study->global_best.max[t], study->global_best.max[t - 1]);  // best-so-far curves
      }
    }
  }
  EXPECT_EQ(c.standard.algorithm, PsoAlgorithm::Standard);
  EXPECT_EQ(c.improved.algorithm, PsoAlgorithm::Improved);
}

}  // namespace
}  // namespace lgsim
