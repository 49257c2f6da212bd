// The update laws of the particle swarm optimiser as pure functions, each testable on its own.
// Reference: Xu et al. 2022 section 4.2, Eqs. 22, 23, 26 and 27, with the corrections of spec
// section 9 (Eq. 22's cognitive term is c1 r1 (P_ij - X_ij); Eq. 27's minus sign is a plus) and the
// project's rules of spec section 10 "PSO details" (velocity initialisation, clipping, natural selection).
#pragma once

#include <span>
#include <vector>

#include "controller/tuning/pso_bounds.hpp"

namespace lgsim {

/// One particle i of the swarm. Minimisation: lower fitness is better.
struct PsoParticle {
  std::vector<double> position;       ///< X_i: current position, inside the bounds
  std::vector<double> velocity;       ///< V_i: current velocity, |V_ij| <= v_max_j
  double fitness = 0.0;               ///< f(X_i): fitness of the current position
  std::vector<double> best_position;  ///< P_i: best position this particle has evaluated
  double best_fitness = 0.0;          ///< f(P_i)

  bool operator==(const PsoParticle&) const = default;
};

namespace pso {

/// Eq. 23: w(t) = w_start - (w_start - w_end) t / t_max, the standard PSO's linearly decreasing inertia.
/// t is clamped to [0, t_max], so w(0) = w_start and w(t_max) = w_end; t_max <= 0 gives w_start.
[[nodiscard]] double linearInertia(int t, int t_max, double w_start, double w_end);

/// Eq. 26: c1 = c2 = c_max - (c_max - c_min) t / T, the improved PSO's synchronous learning factors.
/// t is clamped to [0, t_max], so c(0) = c_max and c(t_max) = c_min; t_max <= 0 gives c_max.
[[nodiscard]] double synchronousLearningFactor(int t, int t_max, double c_max, double c_min);

/// Eq. 27, sign corrected (spec 9): the improved PSO's adaptive inertia of one particle,
///   w = w_min + (w_max - w_min) (f - f_min) / (f_avg - f_min)   if f <= f_avg,
///   w = w_max                                                    if f >  f_avg,
/// and w = w_min when f_avg <= f_min (a swarm of equal fitness). f, f_min and f_avg are the current
/// iteration's (spec 10). The ratio is clamped to [0, 1], so w is in [w_min, w_max] for any input.
[[nodiscard]] double adaptiveInertia(double f, double f_min, double f_avg, double w_min, double w_max);

/// Eq. 22 (corrected, spec 9) and Eq. 26, for every coordinate j of one particle:
///   V_ij <- w V_ij + c1 r1_j (P_ij - X_ij) + c2 r2_j (G_j - X_ij), then clipped to [-v_max_j, v_max_j].
/// r1 and r2 hold one uniform [0, 1) number per coordinate (spec 7: drawn per particle and per
/// dimension). All spans have bounds.size() elements.
void updateVelocity(PsoParticle& particle, std::span<const double> global_best, double w, double c1, double c2,
                    std::span<const double> r1, std::span<const double> r2, const PsoBounds& bounds);

/// Second line of Eq. 22: X_ij <- X_ij + V_ij, clipped to [lower_j, upper_j]; a coordinate that was
/// clipped has its velocity set to zero (spec 10).
void moveWithinBounds(PsoParticle& particle, const PsoBounds& bounds);

/// Personal best update: P_i <- X_i when f(X_i) < f(P_i) (strictly: a tie keeps the older best).
void updatePersonalBest(PsoParticle& particle);

/// Natural selection of the improved PSO (spec 10, after Angeline 1998; the paper does not define it):
/// rank the particles by current fitness (stable sort, so ties keep index order); for k = 0 .. N/2 - 1
/// the k-th worst takes the k-th best's position, velocity and current fitness. Personal bests are
/// kept. With an odd N the middle particle is untouched. Call it after the bests are updated and before
/// the velocity update.
void naturalSelection(std::vector<PsoParticle>& particles);

}  // namespace pso
}  // namespace lgsim
