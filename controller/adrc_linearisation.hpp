// The sampled ADRC closed loop linearised about a braking operating point (issue 10 item 5; spec 10: "implement a
// numerical check of the linearised closed loop instead of transcribing" the paper's section 4.3 proof).
// Plant (continuous, one braked wheel, the hub speed v held: it changes over seconds, the loop over milliseconds):
//   J d(omega)/dt = mu'(s*) Fz r d(s_f) - Bw d(omega) - Kb d(P)           (wheel, paper Eq. 4)
//   s_f = kappa with sigma d(kappa)/dt = -r d(omega) - v d(kappa)         (relaxation, spec 2)
//       = lambda = -r d(omega) / v without relaxation
//   tau d(P)/dt = d(Pc delayed) - d(P)                                     (valve lag; the rate limit is inactive
//                                                                            for small deviations)
//   tau_m d(Pm)/dt = d(P) - d(Pm)                                          (pressure transducer, feed (c))
// discretised exactly over h with the command held (zero-order hold, spec 10), the transport delay as
// round(delay / h) discrete delay states, the wheel-speed sensor's latency as ceil(latency / h) on the measured slip. Controller: the ADRC's update (controller/adrc.cpp) with fhan and fal in
// their linear zones (|e| <= delta: fal(e, alpha, delta) = e / delta^(1 - alpha); near the origin
// fhan(x1, x2, r, h0) = -(x1 + 2 h0 x2) / h0^2), b0 = r / (Jw v), sensors without noise (the latency kept), the ESO fed as the parameters say
// and, with measurement_td_h0_s > 0, the measured slip through the measurement TD (two more states).
// The closed-loop matrix is built column by column by applying the loop's one-sample linear map to unit vectors,
// the map written in the same order as the controller's code.
#pragma once

#include <Eigen/Dense>
#include <functional>

#include "controller/adrc.hpp"
#include "controller/controller.hpp"
#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/tire_slip.hpp"

namespace lgsim {

/// The operating point and the plant there.
struct SlipLoopPoint {
  double speed_mps = 40.0;          ///< v, held [m/s], > 1
  double load_N = 60e3;             ///< Fz on the braked wheel [N]
  double slip = 0.1;                ///< s*: operating slip [-]
  PacejkaCoefficients tire;         ///< the runway
  bool relaxation = true;           ///< relaxed slip state; false: instantaneous slip
  double relaxation_length_m = 0.25;  ///< sigma [m]
  double carcass_damping_time_s = kDefaultCarcassDampingTime_s;  ///< tau_c of (M3c) [s], >= 0; 0: (M3)
  double radius_m = 0.35;           ///< r [m]
  double inertia_kgm2 = 3.6;        ///< Jw [kg m^2]
  double bearing_damping_Nms = 1.0; ///< Bw [N m s]
  BrakeActuatorParams valve;        ///< the plant's valve and torque gain
  double transducer_lag_s = 0.0;    ///< tau_m of the pressure transducer (feed (c)) [s]
  double sensor_latency_s = 0.0;    ///< the wheel-speed reading's age, as latencySamples() delay states [s]
  /// The radius the sensor converts wheel speed with: 0, the plant's radius_m (ideal sensors give the tire's
  /// slip); otherwise the controller's (a non-ideal sensor's r, spec 10) [m].
  double measurement_radius_m = 0.0;
};

/// The samples a reading `latency` old lags by: the sensor (controller/sensors.cpp) hands over the newest reading at
/// least that old, so ceil(latency / h) (0 for no latency).
[[nodiscard]] inline int latencySamples(double latency_s, double h_s) {
  return latency_s > 0.0 ? static_cast<int>(std::ceil(latency_s / h_s - 1e-9)) : 0;
}

/// The measured slip with the sensor's latency: a line of past slips, newest first, that the loop carries.
struct SlipMeasurementDelay {
  int offset = 0;   ///< the line's first state in the loop's vector
  int samples = 0;  ///< latencySamples(); 0: the slip of this sample
  /// What the controller reads at t_k given the loop's state x (the slip `now` from the plant's state).
  [[nodiscard]] double measured(const Eigen::VectorXd& x, double now) const {
    return samples == 0 ? now : x(offset + samples - 1);
  }
  /// Shifts the line into y: y holds the slip of t_k for the next sample.
  void shift(const Eigen::VectorXd& x, double now, Eigen::VectorXd& y) const {
    if (samples == 0) return;
    y(offset) = now;
    for (int j = 1; j < samples; ++j) y(offset + j) = x(offset + j - 1);
  }
};

/// The continuous plant x_dot = A x + B d(Pc delayed), x = (omega, [kappa,] P, [Pm when tau_m > 0]).
struct WheelSlipPlant {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
};
[[nodiscard]] WheelSlipPlant wheelSlipPlant(const SlipLoopPoint& point);

/// The plant over one sample with the input held (zero-order hold, spec 10): x+ = Phi x + Gamma u.
struct DiscreteWheelSlipPlant {
  Eigen::MatrixXd Phi;
  Eigen::VectorXd Gamma;
};
/// Exact: exp([[A, B], [0, 0]] h) = [[Phi, Gamma], [0, 1]].
[[nodiscard]] DiscreteWheelSlipPlant discretise(const WheelSlipPlant& plant, double h_s);

/// The plant side of a loop linearisation: the point's plant discretised over h (with the transducer's state only for
/// feed (c)), its size, and where the pressure and the pressure the ESO reads sit in its state.
struct LoopPlant {
  DiscreteWheelSlipPlant discrete;
  int states = 0;            ///< np
  int pressure = 0;          ///< index of P
  int read_pressure = 0;     ///< index of the transducer's Pm under feed (c) with a lag, else of P
};
/// Throws InputError for a speed at or below 1 m/s.
[[nodiscard]] LoopPlant loopPlant(const SlipLoopPoint& point, EsoFeed feed, double h_s);

/// The discrete closed-loop matrix over one sample and its largest eigenvalue magnitude.
struct LinearisedLoop {
  Eigen::MatrixXd A;
  double spectral_radius = 0.0;  ///< |z|max: stable below 1
  int delay_samples = 0;         ///< the plant valve's delay as discrete states (round(delay / h))
  double dominant_frequency_Hz = 0.0;  ///< |arg z| / (2 pi h) of the eigenvalue of largest magnitude
};
[[nodiscard]] LinearisedLoop linearisedAdrcLoop(const AdrcParams& gains, const ControllerContext& ctx,
                                                const SlipLoopPoint& point);

/// The tracking differentiator's one-sample matrix in fhan's linear zone: (v1, v2) -> (v1, v2) next.
[[nodiscard]] Eigen::Matrix2d linearisedTrackingDifferentiator(double h_s, double h0_s);

/// The eigenvalues of a square matrix, computed on a diagonally balanced copy D^-1 A D (powers of 2, Parlett and
/// Reinsch 1969): the loop matrices mix pascals with slips and radians per second, entries from 1e-9 to 1e8, on
/// which the unbalanced QR iteration loses up to 1e-2 in |z|.
[[nodiscard]] Eigen::VectorXcd balancedEigenvalues(const Eigen::MatrixXd& A);

/// Largest eigenvalue magnitude of a square matrix (balancedEigenvalues).
[[nodiscard]] double spectralRadius(const Eigen::MatrixXd& A);

/// The loop matrix built column by column from its one-sample linear map (applied to unit vectors), with its
/// spectral radius and the dominant eigenvalue's frequency |arg z| / (2 pi h).
[[nodiscard]] LinearisedLoop loopFromMap(int states, double h_s,
                                         const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& step);

/// fal's slope in its linear zone: fal(e, alpha, delta) = e / delta^(1 - alpha) (spec 6).
[[nodiscard]] double falSlope(double alpha, double delta);

}  // namespace lgsim
