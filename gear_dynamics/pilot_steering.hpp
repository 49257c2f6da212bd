// The pilot's nose-wheel steering: a steering angle from the lateral deviation, the heading and the yaw rate,
// limited in angle and rate. Reference: spec 12 ("or steered by a pilot model ... limited to +-10 deg and 20 deg/s").
//
// Axes: x along the runway in the landing direction, y to the left of the centreline, z up; the heading psi, the
// yaw rate r and the steering angle delta are positive counter-clockwise seen from above (nose, or wheel, to the
// left). The law is proportional, on the CG's lateral deviation y, the heading psi and the yaw rate r:
//   delta_cmd = -(k_y y + k_psi psi + k_r r),
// then the rate limit, then the angle limit (pilotSteeringAngle).
//
// Where the default gains come from: the kinematic bicycle. With the main wheels rolling without side slip and the
// nose wheel at delta, the aircraft turns about a point on the main axle's line, r = v tan(delta) / L with the
// wheelbase L = a + b (main contact a aft of the CG, nose contact b ahead: 4.5 m for fighter_chute). At the main
// axle, y_m' = v sin(psi). Linearised (small angles), with the kinematic yaw rate fed back,
//   delta = -(k_y y + k_psi psi) / (1 + k_r v / L),   psi' = v delta / L,   y_m'' = v psi' = v^2 delta / L,
// so, writing g = v^2 / (L + k_r v),
//   y'' + (g k_psi / v) y' + g k_y y = 0:   omega_n^2 = k_y v^2 / (L + k_r v),
//   zeta = k_psi / (2 sqrt(k_y (L + k_r v))).
// Without the yaw-rate term the damping ratio does not depend on the speed at all (zeta = k_psi / (2 sqrt(k_y L)));
// the term lowers it slowly with the speed. Defaults:
//   - k_y = 0.008 rad/m: omega_n = 2.4 rad/s at 70 m/s (a pilot's tracking bandwidth; an offset of 1 m asks for
//     0.46 deg, so offsets up to about 20 m stay inside the 10 deg limit), 0.41 rad/s at 10 m/s;
//   - k_psi = 0.38: zeta = 1.0 with k_r = 0 (critical damping: no overshoot);
//   - k_r = 0.03 s: zeta = 0.97 at 10 m/s and 0.83 at 70 m/s (an overshoot of an initial offset of at most
//     exp(-pi zeta / sqrt(1 - zeta^2)) = 1 %). The yaw-rate term is not needed by the kinematic bicycle; it answers a
//     yaw the steering did not make (the brakes' yaw moment on a split-mu runway) before a heading has built up, and
//     damps the lags the bicycle leaves out (tire relaxation, yaw inertia).
// The CG's deviation is y_m + a sin(psi): the gain on psi is in effect k_psi + k_y a, 1 % more; the bicycle test
// (tests/test_pilot_steering.cpp) measures at the CG.
#pragma once

#include <numbers>

namespace lgsim {

struct PilotSteeringParams {
  double lateral_gain_rad_per_m = 0.008;  ///< k_y: steering per metre of lateral deviation [rad/m], >= 0
  double heading_gain = 0.38;             ///< k_psi: steering per radian of heading [rad/rad], >= 0
  double yaw_rate_gain_s = 0.03;          ///< k_r: steering per rad/s of yaw rate [rad/(rad/s) = s], >= 0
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
