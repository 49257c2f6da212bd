// The pilot's nose-wheel steering: a steering angle from the lateral deviation, the heading and the yaw rate,
// limited in angle and rate. Reference: spec 12 ("or steered by a pilot model ... limited to +-10 deg and 20 deg/s").
//
// Axes: x along the runway in the landing direction, y to the left of the centreline, z up; the heading psi, the
// yaw rate r and the steering angle delta are positive counter-clockwise seen from above (nose, or wheel, to the
// left). The law is proportional, on the CG's lateral deviation y, the heading psi and the yaw rate r:
//   delta_cmd = -(k_y y + k_psi psi + k_r r),
// then the rate limit, then the angle limit (pilotSteeringAngle).
//
// The kinematic bicycle (the main wheels rolling without side slip, the nose wheel at delta): the aircraft turns about
// a point on the main axle's line, r = v tan(delta) / L with the wheelbase L = a + b (main contact a aft of the CG,
// nose contact b ahead: 4.5 m for fighter_chute). At the main axle, y_m' = v sin(psi). Linearised (small angles),
// with the kinematic yaw rate fed back,
//   delta = -(k_y y + k_psi psi) / (1 + k_r v / L),   psi' = v delta / L,   y_m'' = v psi' = v^2 delta / L,
// so, writing g = v^2 / (L + k_r v),
//   y'' + (g k_psi / v) y' + g k_y y = 0:   omega_n^2 = k_y v^2 / (L + k_r v),
//   zeta = k_psi / (2 sqrt(k_y (L + k_r v))).
// Where the default gains come from: NOT the kinematic bicycle, which cannot show what limits the gains on the 3D
// model. Its main wheels have infinite cornering stiffness; the 3D model's have Fz D C_y B_y per radian, less under
// braking (combined slip: Fz mu_y(lambda) / lambda at lambda = 0.1), and the steered nose wheel, 3.9 m ahead of the
// CG with up to twice its static load under braking, has a cornering stiffness whose yaw moment b C_f exceeds the
// mains' a C_r: with the steering held the aircraft is directionally unstable (spec 12), and the pilot's loop must
// stabilise it. The gains were chosen on the linear single-track model with those cornering stiffnesses (per
// wheel Fz from Eqs. 2-3 under braking, the lateral relaxation lengths 0.4 m nose / 0.5 m main, yaw inertia Izz,
// mass m), at 10-70 m/s on dry, ice, dry/wet and dry/ice, braked at lambda = 0.1 and rolling free:
//   - the former defaults (k_y 0.008 rad/m, k_psi 0.38, k_r 0.03 s: zeta 0.83-0.97 in the kinematic bicycle) leave
//     that model unstable above 20-40 m/s when braked (an oscillation of 0.1-0.2 Hz growing in seconds); on the 3D
//     model they swung low-select on dry/wet out to 6.7 m and let two unequally braked runs roll over;
//   - the defaults k_y = 0.004 rad/m, k_psi = 1.5, k_r = 0.8 s are the best damped of a grid over k_y 0.002-0.016,
//     k_psi 0.1-2, k_r 0-3 s on it: every mode stable, damping ratio >= 0.46 in every case (the weakest: ice, braked,
//     70 m/s); the heading and yaw-rate terms are what damp the nose wheel's yaw moment, the lateral term is kept
//     low because it adds stiffness, not damping (tests/test_pilot_steering.cpp holds the linear model's figures).
//     They cannot be run on the kinematic bicycle: its yaw rate answers the steering at once, so the yaw-rate term
//     closes an algebraic loop of gain k_r v / L (12 at 70 m/s, > 1 above 5.6 m/s) that a sampled law turns into a
//     chatter against the rate limit; on the 3D model the yaw inertia and the tires' relaxation are in that loop.
//     The kinematic bicycle's closed-form tests run with the former gains (k_r v / L <= 0.47). An offset of 10 m
//     asks for 2.3 deg of steering; 10 deg answers about 44 m.
// The CG's deviation is y_m + a sin(psi): the gain on psi is in effect k_psi + k_y a; the bicycle test
// (tests/test_pilot_steering.cpp) measures at the CG.
#pragma once

#include <numbers>

namespace lgsim {

struct PilotSteeringParams {
  double lateral_gain_rad_per_m = 0.004;  ///< k_y: steering per metre of lateral deviation [rad/m], >= 0
  double heading_gain = 1.5;              ///< k_psi: steering per radian of heading [rad/rad], >= 0
  double yaw_rate_gain_s = 0.8;           ///< k_r: steering per rad/s of yaw rate [rad/(rad/s) = s], >= 0
  double max_angle_rad = 10.0 * std::numbers::pi / 180.0;  ///< |delta| limit [rad], in (0, 90 deg) (spec 12: 10 deg)
  double max_rate_radps = 20.0 * std::numbers::pi / 180.0;  ///< |delta'| limit [rad/s], > 0 (spec 12: 20 deg/s)
  /// Throws FieldRangeError naming the field.
  void validate() const;
  bool operator==(const PilotSteeringParams&) const = default;
};

/// What the pilot sees at a sample (the axes above).
struct PilotSteeringMeasurement {
  double lateral_deviation_m = 0.0;  ///< y: the CG's distance left of the centreline [m]
  double heading_rad = 0.0;          ///< psi: the fuselage's heading, 0 along the runway, nose left positive [rad]
  double yaw_rate_radps = 0.0;       ///< r: its rate [rad/s]
};

/// The proportional law delta_cmd = -(k_y y + k_psi psi + k_r r) [rad], before any limit.
[[nodiscard]] double pilotSteeringCommand(const PilotSteeringParams& p, const PilotSteeringMeasurement& m);

/// The steering angle for the next interval of dt_s [rad]: from the previous angle toward the command by at most
/// max_rate dt, then clamped to +-max_angle. dt_s >= 0.
[[nodiscard]] double pilotSteeringAngle(const PilotSteeringParams& p, double previous_angle_rad,
                                        const PilotSteeringMeasurement& m, double dt_s);

}  // namespace lgsim
