#include "controller/sensors.hpp"

#include <cmath>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/param_check.hpp"

namespace lgsim {

void SensorSettings::validate() const {
  requireInRange("wheel_speed_quantum", "radps", wheel_speed_quantum_radps, 0.0, 100.0);
  requireInRange("wheel_speed_noise", "radps", wheel_speed_noise_radps, 0.0, 100.0);
  requireInRange("ground_speed_noise", "mps", ground_speed_noise_mps, 0.0, 100.0);
  requireInRange("latency", "s", latency_s, 0.0, 1.0);
  requireInRange("pressure_lag", "s", pressure_lag_s, 0.0, 1.0);
  requireInRange("pressure_noise", "Pa", pressure_noise_Pa, 0.0, 100e6);
  requireInRange("pressure_quantum", "Pa", pressure_quantum_Pa, 0.0, 100e6);
}

namespace {
/// The transducer's noise stream is seeded apart from the wheel-speed sensors' (a fixed offset of the seed).
std::uint64_t pressureSeed(std::uint64_t seed) { return seed ^ 0x9E3779B97F4A7C15ull; }
}  // namespace

SensorModel::SensorModel(SensorSettings settings)
    : settings_(settings), rng_(settings.seed), pressure_rng_(pressureSeed(settings.seed)) {
  settings_.validate();
}

void SensorModel::reset() {
  rng_.seed(settings_.seed);
  pressure_rng_.seed(pressureSeed(settings_.seed));
  history_.clear();
  pressure_started_ = false;
}

double SensorModel::pressure(const PlantTruth& truth) {
  // First-order lag tau_m x_dot = P - x, solved exactly for the true pressure varying linearly between the last
  // reading and this one (first-order hold): x1 = a x0 + (1 - a) P0 + (P1 - P0) (1 - tau_m (1 - a) / dt),
  // a = exp(-dt / tau_m). It starts at the first reading.
  const double P1 = truth.brake_pressure_Pa;
  const double dt = truth.t_s - pressure_t_s_;
  if (!pressure_started_ || settings_.pressure_lag_s <= 0.0) {
    pressure_state_Pa_ = P1;
  } else if (dt > 0.0) {
    const double a = std::exp(-dt / settings_.pressure_lag_s);
    const double P0 = pressure_input_Pa_;
    pressure_state_Pa_ = a * pressure_state_Pa_ + (1.0 - a) * P0 + (P1 - P0) * (1.0 - settings_.pressure_lag_s * (1.0 - a) / dt);
  }
  pressure_started_ = true;
  pressure_t_s_ = truth.t_s;
  pressure_input_Pa_ = P1;
  double p = pressure_state_Pa_;
  if (settings_.pressure_noise_Pa > 0.0) p += std::normal_distribution<double>(0.0, settings_.pressure_noise_Pa)(pressure_rng_);
  if (settings_.pressure_quantum_Pa > 0.0) p = settings_.pressure_quantum_Pa * std::round(p / settings_.pressure_quantum_Pa);
  return std::max(p, 0.0);
}

double SensorModel::wheelSpeed(double omega) {
  if (settings_.wheel_speed_noise_radps > 0.0)
    omega += std::normal_distribution<double>(0.0, settings_.wheel_speed_noise_radps)(rng_);
  if (settings_.wheel_speed_quantum_radps > 0.0)
    omega = settings_.wheel_speed_quantum_radps * std::round(omega / settings_.wheel_speed_quantum_radps);
  return std::max(omega, 0.0);
}

WheelSensors SensorModel::measure(const PlantTruth& truth, double nominal_radius_m) {
  WheelSensors now;
  now.brake_pressure_Pa = pressure(truth);
  if (settings_.ideal) {
    // Spec 10: ideal measurement gives the controller the tire element's own slip.
    now.wheel_omega_radps = truth.wheel_omega_radps;
    now.ground_speed_mps = truth.speed_mps;
    now.slip = truth.slip;
    return now;
  }
  now.wheel_omega_radps = wheelSpeed(truth.wheel_omega_radps);
  double v = settings_.ground_speed == GroundSpeedSource::NoseWheel
                 ? wheelSpeed(truth.nose_wheel_omega_radps) * truth.nose_wheel_radius_m
                 : truth.speed_mps;
  if (settings_.ground_speed_noise_mps > 0.0)
    v += std::normal_distribution<double>(0.0, settings_.ground_speed_noise_mps)(rng_);
  now.ground_speed_mps = v;
  now.slip = kinematicSlip(v, now.wheel_omega_radps, nominal_radius_m);
  if (settings_.latency_s <= 0.0) return now;

  history_.emplace_back(truth.t_s, now);
  // The newest reading at least `latency` old; before there is one, the oldest.
  const double wanted = truth.t_s - settings_.latency_s + 1e-12;
  while (history_.size() > 1 && history_[1].first <= wanted) history_.pop_front();
  WheelSensors late = history_.front().second;
  late.brake_pressure_Pa = now.brake_pressure_Pa;  // the latency is the wheel-speed channel's, not the transducer's
  return late;
}

}  // namespace lgsim
