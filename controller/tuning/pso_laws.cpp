#include "controller/tuning/pso_laws.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace lgsim::pso {

namespace {
// t / t_max clamped to [0, 1]; 0 when there is no schedule to run over.
double scheduleFraction(int t, int t_max) {
  if (t_max <= 0) return 0.0;
  return static_cast<double>(std::clamp(t, 0, t_max)) / static_cast<double>(t_max);
}
}  // namespace

double linearInertia(int t, int t_max, double w_start, double w_end) {
  return w_start - (w_start - w_end) * scheduleFraction(t, t_max);  // Eq. 23
}

double synchronousLearningFactor(int t, int t_max, double c_max, double c_min) {
  return c_max - (c_max - c_min) * scheduleFraction(t, t_max);  // Eq. 26
}

double adaptiveInertia(double f, double f_min, double f_avg, double w_min, double w_max) {
  if (!(f_avg > f_min)) return w_min;  // equal fitness everywhere (spec 7)
  if (f > f_avg) return w_max;
  const double ratio = std::clamp((f - f_min) / (f_avg - f_min), 0.0, 1.0);
  return w_min + (w_max - w_min) * ratio;  // Eq. 27 with the sign corrected (spec 9)
}

void updateVelocity(PsoParticle& particle, std::span<const double> global_best, double w, double c1, double c2,
                    std::span<const double> r1, std::span<const double> r2, const PsoBounds& bounds) {
  const std::size_t n = bounds.size();
  assert(particle.position.size() == n && particle.velocity.size() == n && particle.best_position.size() == n);
  assert(global_best.size() == n && r1.size() == n && r2.size() == n);
  for (std::size_t j = 0; j < n; ++j) {
    const double x = particle.position[j];
    const double cognitive = c1 * r1[j] * (particle.best_position[j] - x);  // Eq. 22 corrected (spec 9)
    const double social = c2 * r2[j] * (global_best[j] - x);
    const double v_max = bounds[j].v_max;
    particle.velocity[j] = std::clamp(w * particle.velocity[j] + cognitive + social, -v_max, v_max);
  }
}

void moveWithinBounds(PsoParticle& particle, const PsoBounds& bounds) {
  const std::size_t n = bounds.size();
  assert(particle.position.size() == n && particle.velocity.size() == n);
  for (std::size_t j = 0; j < n; ++j) {
    const double moved = particle.position[j] + particle.velocity[j];
    const double clipped = std::clamp(moved, bounds[j].lower, bounds[j].upper);
    if (clipped != moved) particle.velocity[j] = 0.0;  // stopped at the wall (spec 10)
    particle.position[j] = clipped;
  }
}

void updatePersonalBest(PsoParticle& particle) {
  if (particle.fitness < particle.best_fitness) {
    particle.best_fitness = particle.fitness;
    particle.best_position = particle.position;
  }
}

void naturalSelection(std::vector<PsoParticle>& particles) {
  const std::size_t n = particles.size();
  std::vector<std::size_t> rank(n);
  std::iota(rank.begin(), rank.end(), std::size_t{0});
  std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) {
    return particles[a].fitness < particles[b].fitness;
  });
  // Sources (ranks < n/2) and targets (ranks >= n - n/2) are disjoint, so copying in place is safe.
  for (std::size_t k = 0; k < n / 2; ++k) {
    const PsoParticle& better = particles[rank[k]];
    PsoParticle& worse = particles[rank[n - 1 - k]];
    worse.position = better.position;
    worse.velocity = better.velocity;
    worse.fitness = better.fitness;
  }
}

}  // namespace lgsim::pso
