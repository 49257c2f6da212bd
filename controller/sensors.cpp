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
}

SensorModel::SensorModel(SensorSettings settings) : settings_(settings), rng_(settings.seed) { settings_.validate(); }

void SensorModel::reset() {
  rng_.seed(settings_.seed);
  history_.clear();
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
  return history_.front().second;
}

}  // namespace lgsim
