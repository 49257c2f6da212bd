// Aerodynamic, chute and thrust forces, and the quasi-static gear loads of the reduced model.
// Reference: spec section 3 (the paper's Eqs. 1-3, 7-8, corrected per spec section 9).
#pragma once

#include "models/aircraft.hpp"

// The force laws are inline: the reduced model evaluates them several times per integrator step.

namespace lgsim {

/// The forces on the airframe that depend on speed only [N].
struct AirframeForces {
  double drag_N = 0.0;    ///< Fxa = 1/2 rho Cx S v^2, along the runway, backwards
  double lift_N = 0.0;    ///< Fy = 1/2 rho Cy S v^2, up
  double chute_N = 0.0;   ///< Fs = 1/2 rho Csx Ssx v^2 once the chute is out, backwards
  double thrust_N = 0.0;  ///< T0 = T0_ini + Kt v, forwards
};

[[nodiscard]] inline AirframeForces airframeForces(const AircraftParams& ac, double speed_mps, bool chute_out) {
  const double q = 0.5 * ac.air_density_kgpm3 * speed_mps * speed_mps;  // dynamic pressure [Pa]
  AirframeForces f;
  f.drag_N = q * ac.aero.drag_coefficient * ac.aero.reference_area_m2;
  f.lift_N = q * ac.aero.lift_coefficient * ac.aero.reference_area_m2;
  f.chute_N = chute_out ? q * ac.chute.drag_coefficient * ac.chute.area_m2 : 0.0;
  f.thrust_N = ac.thrust.at_rest_N + ac.thrust.slope_N_per_mps * speed_mps;
  return f;
}

/// Vertical gear loads [N].
struct GearLoads {
  double main_per_wheel_N = 0.0;  ///< Fzm: one braked main wheel
  double nose_N = 0.0;            ///< Fzf: the nose gear
};

/// Quasi-static vertical and pitch balance (Eqs. 2-3, spec 3):
/// n Fzm = ((m g - Fy) b + Fs hs - T0 ht) / (a + b + mu hc), Fzf = m g - Fy - n Fzm.
/// `mu_main` is the friction coefficient at the braked main wheels (the braking load transfer).
[[nodiscard]] inline GearLoads quasiStaticGearLoads(const AircraftParams& ac, const AirframeForces& f, double mu_main) {
  const double a = ac.geometry.main_gear_aft_m;
  const double b = ac.geometry.nose_gear_ahead_m;
  const double supported = ac.weight_N() - f.lift_N;
  // Moments about the nose contact: the main gear carries the weight's lever b, the chute's pull hs above
  // the CG lifts the nose (adds to the mains), thrust ht above the CG pushes the nose down, and the main
  // tires' braking friction mu Fzm acting hc below the CG transfers load forward.
  const double n_fzm = (supported * b + f.chute_N * ac.geometry.chute_line_above_cg_m - f.thrust_N * ac.geometry.thrust_line_above_cg_m) /
                       (a + b + mu_main * ac.geometry.cg_height_m);
  GearLoads loads;
  loads.main_per_wheel_N = n_fzm / ac.braked_wheels;
  loads.nose_N = supported - n_fzm;
  return loads;
}

/// The nose-up lift slope dCy/dtheta [1/rad] that makes the lift at a touchdown at `speed` and nose-up
/// `pitch` equal `lift_fraction` of the weight (14 CFR 25.473 assesses the limit sink rate with lift
/// not exceeding weight): (lift_fraction m g / (q S) - Cy) / pitch, q = 1/2 rho v^2. The multibody
/// airframe element applies Cy(theta) = Cy + dCy/dtheta max(theta, 0). Throws std::invalid_argument
/// when pitch <= 0 or the fraction asks for less lift than the ground-roll Cy already gives.
[[nodiscard]] double touchdownLiftSlope(const AircraftParams& ac, double speed_mps, double pitch_rad,
                                        double lift_fraction);

/// The lift coefficient at nose-up pitch theta [-]: Cy(theta) = Cy + dCy/dtheta max(theta, 0), dCy/dtheta the
/// touchdown lift slope (touchdownLiftSlope; 0 for ground starts: the ground-roll Cy of spec 3). Only nose-up
/// pitch adds lift: the slope is the rotation from the ground-roll configuration, not a wing's lift curve
/// (models/multibody/force_elements.hpp, AirframeLoadsElement). Both multibody models' airframe elements use it.
[[nodiscard]] inline double liftCoefficientAtPitch(const AircraftParams& ac, double lift_slope_per_rad, double pitch_rad) {
  return ac.aero.lift_coefficient + lift_slope_per_rad * (pitch_rad > 0.0 ? pitch_rad : 0.0);
}

/// The lift at `speed` and nose-up pitch theta [N]: Cy(theta) q S (liftCoefficientAtPitch), both multibody models'
/// airframe elements. Summed as airframeForces' ground-roll lift Cy q S plus the pitch's share (Cy(theta) - Cy) q S,
/// so that without nose-up pitch it is that lift to the bit, as in the reduced model.
[[nodiscard]] inline double liftAtPitch(const AircraftParams& ac, double speed_mps, double lift_slope_per_rad,
                                        double pitch_rad) {
  const double ground_roll_lift_N = airframeForces(ac, speed_mps, false).lift_N;
  const double q_S = 0.5 * ac.air_density_kgpm3 * speed_mps * speed_mps * ac.aero.reference_area_m2;
  return ground_roll_lift_N +
         q_S * (liftCoefficientAtPitch(ac, lift_slope_per_rad, pitch_rad) - ac.aero.lift_coefficient);
}

/// Longitudinal acceleration m v_dot = T0 - Fxa - Fs - n mu Fzm (spec 3) [m/s^2].
[[nodiscard]] inline double longitudinalAcceleration(const AircraftParams& ac, const AirframeForces& f, double mu_main,
                                double main_load_per_wheel_N) {
  return (f.thrust_N - f.drag_N - f.chute_N - ac.braked_wheels * mu_main * main_load_per_wheel_N) / ac.mass_kg;
}

}  // namespace lgsim
