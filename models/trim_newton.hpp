// The quasi-static trim's solver, shared by the planar and the 3D multibody models: Newton's method on the
// accelerations of the trim unknowns, with a forward-difference Jacobian and a backtracking line search.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <string>

#include "models/aircraft.hpp"

namespace lgsim {

/// A trim has converged when the norm of its accelerations is below this [m/s^2, rad/s^2 mixed].
inline constexpr double kTrimConvergedNorm = 1e-8;

/// Settings of solveTrim.
struct TrimNewtonOptions {
  double converged_norm = 1e-10;  ///< stop once |r| is below this [units of r]
  int max_iterations = 50;        ///< Newton steps [-]
  int max_halvings = 30;          ///< line-search halvings of one step before giving up [-]
  double jacobian_step = 1e-7;    ///< forward-difference step of each unknown [units of z]
};

/// Result of solveTrim: the unknowns and the residual's norm there (not finite when every trial was).
template <int N>
struct TrimNewtonResult {
  Eigen::Matrix<double, N, 1> z;
  double residual_norm = 0.0;
};

/// Solves residual(z) = 0 from z0. The full Newton step is taken whenever it lowers |r| by the Armijo fraction
/// 1e-4 alpha; otherwise it is halved until it does. Why the line search: with a CG 5 m high at 72 m/s the plain
/// iteration stepped across the nose strut's extension stop to a residual 1e5 larger and then to NaN; with it the
/// iteration stalls at a finite residual instead, and continueTrimInSpeed tells a solver that lost its way from an
/// aircraft that has no equilibrium there. `residual` may change its caller's state; on return it was last evaluated
/// at the returned z.
template <int N, class Residual>
[[nodiscard]] TrimNewtonResult<N> solveTrim(Residual&& residual, Eigen::Matrix<double, N, 1> z,
                                            const TrimNewtonOptions& options = {}) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  Vec r = residual(z);
  double norm = r.norm();
  for (int iter = 0; iter < options.max_iterations && norm > options.converged_norm; ++iter) {
    Mat J;
    for (int j = 0; j < N; ++j) {
      Vec zp = z;
      zp[j] += options.jacobian_step;
      J.col(j) = (residual(zp) - r) / options.jacobian_step;
    }
    const Vec step = J.partialPivLu().solve(r);
    bool accepted = false;
    double alpha = 1.0;
    for (int h = 0; h <= options.max_halvings && step.allFinite(); ++h, alpha *= 0.5) {
      const Vec z_trial = z - alpha * step;
      const Vec r_trial = residual(z_trial);
      const double trial_norm = r_trial.norm();
      if (std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm) {
        z = z_trial;
        r = r_trial;
        norm = trial_norm;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      (void)residual(z);  // leave the caller's state at the best point found
      break;
    }
  }
  return {z, norm};
}

/// Where a trim that failed at the target speed is lost: solveTrim continued in speed from rest, in `steps` equal
/// steps, each from the last one's solution. `set_speed(v)` sets the speed the residual is taken at.
template <int N>
struct TrimContinuation {
  bool converged = false;            ///< the trim was followed up to the target speed
  TrimNewtonResult<N> last;          ///< the last converged trim (the target's when converged)
  double last_converged_speed_mps = 0.0;
  double lost_at_speed_mps = 0.0;    ///< the first speed without a converged trim (when not converged)
};

template <int N, class SetSpeed, class Residual>
[[nodiscard]] TrimContinuation<N> continueTrimInSpeed(SetSpeed&& set_speed, Residual&& residual,
                                                      const Eigen::Matrix<double, N, 1>& z_at_rest, double speed_mps,
                                                      double converged_norm, int steps = 16) {
  TrimContinuation<N> c;
  c.last.z = z_at_rest;
  for (int k = 0; k <= steps; ++k) {
    const double v = speed_mps * k / steps;
    set_speed(v);
    const TrimNewtonResult<N> t = solveTrim<N>(residual, c.last.z);
    if (!(t.residual_norm <= converged_norm)) {
      c.lost_at_speed_mps = v;
      set_speed(c.last_converged_speed_mps);
      (void)residual(c.last.z);
      return c;
    }
    c.last = t;
    c.last_converged_speed_mps = v;
  }
  c.converged = true;
  return c;
}

/// The bad-input message of a ground start whose trim is lost before the initial speed (continueTrimInSpeed): the
/// aircraft has no quasi-static equilibrium on its gear there, so there is no state to start the run from. Measured
/// cause (a CG 5 m high, the reference aircraft at 72 m/s): the lift and the chute unload the nose and pitch the
/// aircraft nose up; a high CG then shifts aft by hc theta, unloading the nose further faster than the nose strut's
/// gas spring extends to follow, and the equilibrium branch folds (nose stroke 0.13 m at 49.5 m/s, 0.065 m at 67.5 m/s,
/// none at 72 m/s).
template <int N>
[[nodiscard]] std::string trimLostMessage(const std::string& model, const AircraftParams& ac, double speed_mps,
                                          const TrimContinuation<N>& path) {
  std::ostringstream m;
  m << "aircraft '" << ac.name << "' has no quasi-static equilibrium on its gear at " << speed_mps << " m/s on model "
    << model << " (the trim, followed in speed from rest, is lost between " << path.last_converged_speed_mps << " and "
    << path.lost_at_speed_mps << " m/s: the pitch diverges as the nose unloads); lower geometry.cg_height_m ("
    << ac.geometry.cg_height_m << " m), the lift or the chute, or stiffen the nose strut (gear.nose.strut), or start "
    << "slower (initial.speed_mps)";
  return m.str();
}

}  // namespace lgsim
