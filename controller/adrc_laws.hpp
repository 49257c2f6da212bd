// The pure laws of Han's active disturbance rejection control, testable without a plant.
// Reference: spec section 6 (ADRC, canonical fhan and fal), the paper's Eqs. 17 (TD) and 18 (ESO),
// J. Han, "From PID to active disturbance rejection control", IEEE Trans. Ind. Electron. 56(3), 2009.
#pragma once

namespace lgsim::adrc {

/// sign(x) with sign(0) = 0 (spec 6: the fhan formulas need the zero case).
[[nodiscard]] double sign(double x);

/// fal(e, alpha, delta): e / delta^(1 - alpha) for |e| <= delta, else |e|^alpha sign(e) (spec 6).
/// Continuous at |e| = delta; linear near zero so that a small error has a finite gain delta^(alpha - 1).
[[nodiscard]] double fal(double e, double alpha, double delta);

/// Han's time-optimal synthesis function fhan(x1, x2, r, h) for the discrete double integrator
/// x1' = x2, x2' = u, |u| <= r (spec 6, canonical form). Drives x1 to 0 without overshoot.
/// @param x1 position error, @param x2 rate, @param r acceleration limit (speed factor) [units/s^2],
/// @param h  filter factor [s], > 0
[[nodiscard]] double fhan(double x1, double x2, double r, double h);

/// Tracking differentiator (Eq. 17): v1 follows the reference as fast as r0 allows, v2 is its rate.
struct TrackingDifferentiator {
  double v1 = 0.0;  ///< tracked reference
  double v2 = 0.0;  ///< its rate [1/s]
  /// One sample of length h [s] toward `reference`, with speed factor r0 and filter factor h0 [s].
  void step(double reference, double r0, double h0, double h);
};

/// Gains of the third-order extended state observer (Eq. 18).
struct EsoGains {
  double beta01 = 0.0;  ///< [1/s]
  double beta02 = 0.0;  ///< [1/s^2] (times the fal(0.5) scale)
  double beta03 = 0.0;  ///< [1/s^3] (times the fal(0.25) scale)
  double delta = 0.01;  ///< linear zone of fal [units of y]
};

/// Third-order ESO for y'' = f + b0 u (Eq. 18): z1 ~ y, z2 ~ y', z3 ~ f (the total disturbance).
struct ExtendedStateObserver {
  double z1 = 0.0;
  double z2 = 0.0;
  double z3 = 0.0;
  /// One explicit Euler sample of length h [s] with measurement y and the input u actually applied
  /// over the sample, seen through the input gain b0.
  void step(double y, double b0_times_u, const EsoGains& g, double h);
};

/// Second-order ESO for a first-order plant y' = f + b0 u (Han's ESO one order down; the `adrc_torque`
/// controller, where u is the brake torque itself): z1 ~ y, z2 ~ f (the total disturbance).
///   e = z1 - y; z1 += h (z2 - beta01 e + b0 u); z2 += h (-beta02 fal(e, 0.5, delta)).
/// The Euler step splits into a correction by the measurement at t_k and a prediction by the input over
/// [t_k, t_k+1], so that a controller can use the corrected estimates for its law at t_k and predict once it knows
/// the input it applied (correct then predict is exactly `step`).
struct FirstOrderEso {
  double z1 = 0.0;
  double z2 = 0.0;
  /// One explicit Euler sample of length h [s]: measurement y at t_k, the input over [t_k, t_k+1] through b0.
  void step(double y, double b0_times_u, double beta01, double beta02, double delta, double h);
  /// The measurement's part of the step: z1 -= h beta01 e, z2 -= h beta02 fal(e, 0.5, delta), e = z1 - y.
  void correct(double y, double beta01, double beta02, double delta, double h);
  /// The model's part, after correct(): z1 += h (z2 before the correction + b0 u).
  void predict(double b0_times_u, double h);

 private:
  double z2_before_correction_ = 0.0;
};

}  // namespace lgsim::adrc
