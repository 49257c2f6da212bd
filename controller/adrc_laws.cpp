#include "controller/adrc_laws.hpp"

#include <cmath>

namespace lgsim::adrc {

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

double fal(double e, double alpha, double delta) {
  if (std::abs(e) <= delta) return e / std::pow(delta, 1.0 - alpha);
  return std::pow(std::abs(e), alpha) * sign(e);
}

double fhan(double x1, double x2, double r, double h) {
  // Spec 6, canonical form (Han 2009, Eq. 19 there).
  const double d = r * h * h;
  const double a0 = h * x2;
  const double y = x1 + a0;
  const double a1 = std::sqrt(d * (d + 8.0 * std::abs(y)));
  const double a2 = a0 + sign(y) * (a1 - d) / 2.0;
  const double sy = (sign(y + d) - sign(y - d)) / 2.0;
  const double a = (a0 + y - a2) * sy + a2;
  const double sa = (sign(a + d) - sign(a - d)) / 2.0;
  return -r * (a / d - sign(a)) * sa - r * sign(a);
}

void TrackingDifferentiator::step(double reference, double r0, double h0, double h) {
  // Eq. 17: fh = fhan(v1 - v, v2, r0, h0); v1 += h v2; v2 += h fh.
  const double fh = fhan(v1 - reference, v2, r0, h0);
  v1 += h * v2;
  v2 += h * fh;
}

void ExtendedStateObserver::step(double y, double b0_times_u, const EsoGains& g, double h) {
  // Eq. 18.
  const double e = z1 - y;
  const double fe = fal(e, 0.5, g.delta);
  const double fe1 = fal(e, 0.25, g.delta);
  const double z1_next = z1 + h * (z2 - g.beta01 * e);
  const double z2_next = z2 + h * (z3 - g.beta02 * fe + b0_times_u);
  const double z3_next = z3 + h * (-g.beta03 * fe1);
  z1 = z1_next;
  z2 = z2_next;
  z3 = z3_next;
}

void FirstOrderEso::step(double y, double b0_times_u, double beta01, double beta02, double delta, double h) {
  // Eq. 18 one order down: z1 follows y, z2 the disturbance that y' has beyond b0 u;
  // z1 += h (z2 - beta01 e + b0 u), z2 += h (-beta02 fal(e, 0.5, delta)), both from the values at t_k.
  correct(y, beta01, beta02, delta, h);
  predict(b0_times_u, h);
}

void FirstOrderEso::correct(double y, double beta01, double beta02, double delta, double h) {
  const double e = z1 - y;
  z2_before_correction_ = z2;
  z1 -= h * beta01 * e;
  z2 -= h * beta02 * fal(e, 0.5, delta);
}

void FirstOrderEso::predict(double b0_times_u, double h) { z1 += h * (z2_before_correction_ + b0_times_u); }

}  // namespace lgsim::adrc
