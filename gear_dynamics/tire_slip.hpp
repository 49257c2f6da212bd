// Longitudinal slip of a braked tire and its relaxation-length transient.
// Reference: spec section 2 (Eq. 9 of the paper, tire transient) and section 10 (slip convention).
#pragma once

#include <algorithm>
#include <cmath>

namespace lgsim {

/// Below this hub speed the slip denominator is held at this value [m/s] (spec 10), so the slip of
/// a wheel at rest is the finite (v - omega R) / 1 m/s rather than 0/0. This is the regularisation
/// of the v -> 0 singularity asked for in spec 2.
inline constexpr double kSlipSpeedFloor_mps = 1.0;

/// Kinematic slip lambda = (v - omega R) / max(|v|, 1 m/s) [-]; positive when braking.
/// @param hub_speed_mps   v: hub velocity along the runway [m/s]
/// @param wheel_omega_radps omega: wheel spin rate, positive rolling forward [rad/s]
/// @param radius_m        R: rolling (loaded) radius [m]
[[nodiscard]] inline double kinematicSlip(double hub_speed_mps, double wheel_omega_radps, double radius_m) {
  return (hub_speed_mps - wheel_omega_radps * radius_m) / std::max(std::abs(hub_speed_mps), kSlipSpeedFloor_mps);
}

/// Rate of the relaxed slip state kappa: sigma kappa_dot + |v| kappa = v - omega R (spec 2).
/// Written with the same speed floor as the kinematic slip, so that kappa settles on the kinematic slip
/// at every speed: kappa_dot = (v - omega R - max(|v|, 1) kappa) / sigma.
[[nodiscard]] inline double relaxedSlipRate(double kappa, double hub_speed_mps, double wheel_omega_radps,
                                            double radius_m, double relaxation_length_m) {
  return (hub_speed_mps - wheel_omega_radps * radius_m -
          std::max(std::abs(hub_speed_mps), kSlipSpeedFloor_mps) * kappa) /
         relaxation_length_m;
}

/// Share of the relaxation length sigma left to a tire at slip kappa [-], in [share_min, 1].
/// (M3) stores a carcass deflection u = sigma kappa; with a constant sigma it grows to 0.25 m at a locked
/// wheel, and the softening force mu(kappa) Fz stores far more energy in it than a carcass can (a wheel released
/// from a lock on dry was thrown past rolling by 15-24 m/s). A carcass is a spring, c_x = Fz mu'(0) / sigma
/// (sigma = slip stiffness / carcass stiffness); the tread slides once the spring carries the friction force,
/// so its deflection is u = Fx / c_x = sigma mu(kappa) / mu'(0). Holding u = sigma_eff kappa to that gives
///     sigma_eff = sigma (mu(kappa) / kappa) / mu'(0)                                        (M3a)
/// the secant slip stiffness over the initial one: 1 at small slip, 0.46 at lambda = 0.1 on dry and 0.04 at a
/// lock (the relaxation length of a brush tire falls as its sliding zone grows). The floor share_min keeps the
/// rate |v| / sigma_eff bounded for fixed-step integration.
/// @param mu_at_kappa     mu(kappa) [-]
/// @param kappa           relaxed slip [-]
/// @param slope_at_zero   mu'(0) of the runway under the tire (B C D for the magic formula) [-]
/// @param share_min       floor of the share [-], in (0, 1]; 1 keeps sigma constant
[[nodiscard]] inline double slidingRelaxationShare(double mu_at_kappa, double kappa, double slope_at_zero,
                                                   double share_min) {
  if (share_min >= 1.0 || !(std::abs(kappa) > 1e-9) || !(slope_at_zero > 0.0)) return 1.0;
  return std::clamp((mu_at_kappa / kappa) / slope_at_zero, share_min, 1.0);
}

/// Weight of the relaxed slip in the slip the friction law is evaluated at, at hub speed v [-].
/// The relaxation model (spec 2) stores a carcass deflection u = sigma kappa that grows without bound with
/// the slip (u = sigma at a locked wheel, where a real tread slides at a few centimetres), and its damping,
/// |v| / sigma, vanishes with the speed: at low speed a released, deeply slipping wheel is spun up past
/// rolling by that stored deflection (measured: slip down to -1.7 at 3.6 m/s under a brake alone). The
/// standard low-speed treatment is to hand the force over to the instantaneous slip there (docs/model.md,
/// "Low-speed tire"): weight 1 at |v| >= v_b, 0 at |v| <= v_b / 2, a C1 cubic between; v_b = 0 keeps the
/// relaxed slip at every speed.
/// @param hub_speed_mps     v [m/s]
/// @param blend_speed_mps   v_b [m/s], >= 0
[[nodiscard]] inline double relaxedSlipWeight(double hub_speed_mps, double blend_speed_mps) {
  if (!(blend_speed_mps > 0.0)) return 1.0;
  const double s = std::clamp((std::abs(hub_speed_mps) - 0.5 * blend_speed_mps) / (0.5 * blend_speed_mps), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

/// The slip the friction law is evaluated at with the relaxation-length tire: the relaxed slip kappa above
/// v_b, the kinematic slip below v_b / 2, blended between (relaxedSlipWeight).
[[nodiscard]] inline double relaxedForceSlip(double relaxed_slip, double kinematic_slip, double hub_speed_mps,
                                             double blend_speed_mps) {
  const double w = relaxedSlipWeight(hub_speed_mps, blend_speed_mps);
  return w * relaxed_slip + (1.0 - w) * kinematic_slip;
}

/// The carcass damper's time tau_c = d_x / c_x by default [s] (M3c, docs/model.md 3.4). Linearised about rolling,
/// the wheel-tire spin mode of (M3) has omega_n0 = sqrt(R^2 Fz mu'(0) / (J sigma)) (387 rad/s for the reference main
/// wheel at its static load on dry, 240 wet, 162 on ice) and, with the damper, the damping ratio
///     zeta = (b + omega_n0^2 tau_c) / (2 omega_n0 sqrt(1 + b tau_c)),   b = max(|v|, 1 m/s) / sigma
/// (zeta = b / (2 omega_n0) without it: 0.06 at 12 m/s on dry, where controllers drove the mode into a limit cycle).
/// 5 ms is the value that brings zeta to about 0.5 or more on the three named runways from v_b = 12 m/s to 72 m/s:
/// 0.86-0.92 on dry, 0.63-0.77 wet, 0.496-0.83 on ice (the least, 0.496, on ice at 12 m/s).
inline constexpr double kDefaultCarcassDampingTime_s = 0.005;

/// The sliding tread's floor s_min by default [-] (M3a, slidingRelaxationShare; docs/model.md 3.4). It bounds the carcass
/// deflection (M3) can store at a lock to what the carcass spring holds when the tread slides, so a wheel released from
/// a lock runs ahead of rolling only on that (a main wheel on dry at 12 m/s: slip -0.19 against the bound -0.37; with a
/// constant sigma -1.30). 0.1 keeps the rate |v| / sigma_eff of a locked wheel within 10x that at rolling.
inline constexpr double kDefaultSlidingShareMin = 0.1;

/// The relaxation-length tire's parameters as its slip law needs them (TireParams holds them per tire).
struct RelaxedSlipLaw {
  double relaxation_length_m = 0.25;     ///< sigma [m], > 0
  double blend_speed_mps = 12.0;         ///< v_b (relaxedSlipWeight) [m/s], >= 0
  double sliding_share_min = kDefaultSlidingShareMin;  ///< s_min (slidingRelaxationShare) [-], in (0, 1]; 1: off
  /// tau_c = d_x / c_x, carcass damper over carcass spring [s], >= 0; 0: (M3) alone
  double carcass_damping_time_s = kDefaultCarcassDampingTime_s;
};

/// The relaxed slip's rate and the slip the friction law is evaluated at.
struct RelaxedSlip {
  double kappa_rate = 0.0;  ///< kappa_dot [1/s]
  double force_slip = 0.0;  ///< the slip mu is taken at [-]
};

/// Share of a step in the kinematic slip that the force slip of (M3c) takes at once [-], in [0, 1):
/// tau_c V / (sigma_eff + tau_c V), V = max(|v|, 1 m/s) (relaxedTireSlip).
[[nodiscard]] inline double carcassDamperShare(double carcass_damping_time_s, double sigma_eff_m, double hub_speed_mps) {
  const double damper_length = carcass_damping_time_s * std::max(std::abs(hub_speed_mps), kSlipSpeedFloor_mps);
  return damper_length / (sigma_eff_m + damper_length);
}

/// One evaluation of the relaxation-length tire (docs/model.md, M3 with M3a-M3c): the single-contact-point tire,
/// a carcass spring c_x = Fz mu'(0) / sigma and, beside it, a damper d_x = tau_c c_x between the rim and the contact
/// patch (Rill, "First order tire dynamics", ECCM 2006; Pacejka, Tire and Vehicle Dynamics, 3rd ed. 2012, ch. 7).
/// The carcass deflection u = sigma kappa uncoiling at u_dot leaves the patch sliding at the slip
/// lambda_c = lambda - u_dot / V, and the patch's force is the carcass's: C lambda_c = c_x (u + tau_c u_dot), so
///     (sigma_eff + tau_c V) kappa_dot = V (lambda - kappa),   force slip lambda_c = kappa + tau_c kappa_dot    (M3c)
/// with V = max(|v|, 1 m/s) (the floor of M1) and sigma_eff the sliding tread's length (M3a). tau_c = 0 is (M3);
/// lambda_c lies between kappa and lambda, so the force never runs past the kinematic slip. Below v_b the result is
/// handed to the kinematic slip (M3b).
/// @param mu_at_kappa    mu(kappa) on the runway under the tire [-]
/// @param slope_at_zero  mu'(0) there [-] (0: sigma constant)
[[nodiscard]] inline RelaxedSlip relaxedTireSlip(const RelaxedSlipLaw& law, double kappa, double mu_at_kappa,
                                                 double slope_at_zero, double hub_speed_mps,
                                                 double wheel_omega_radps, double radius_m) {
  const double kinematic = kinematicSlip(hub_speed_mps, wheel_omega_radps, radius_m);
  const double sigma_eff =
      law.relaxation_length_m * slidingRelaxationShare(mu_at_kappa, kappa, slope_at_zero, law.sliding_share_min);
  const double damper_length = law.carcass_damping_time_s * std::max(std::abs(hub_speed_mps), kSlipSpeedFloor_mps);
  RelaxedSlip r;
  r.kappa_rate = relaxedSlipRate(kappa, hub_speed_mps, wheel_omega_radps, radius_m, sigma_eff + damper_length);
  r.force_slip = relaxedForceSlip(kappa + law.carcass_damping_time_s * r.kappa_rate, kinematic, hub_speed_mps,
                                  law.blend_speed_mps);
  return r;
}

}  // namespace lgsim
