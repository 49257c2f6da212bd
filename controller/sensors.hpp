// Measurement models of the anti-skid's sensors (issue 4 item 5; spec 6 "measured inputs", spec 10 "slip").
// Ideal by default: the controller sees the tire element's own slip, wheel speed and hub speed. Otherwise the
// slip is computed from what the sensors report, with the nominal wheel radius, never read from the model:
//   - reference ground speed: the truth, or the free nose wheel's omega times its radius;
//   - wheel-speed quantisation (a tooth-wheel sensor's resolution), Gaussian noise (seeded, reproducible);
//   - latency: the controller sees the measurement taken `latency_s` earlier.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <utility>

#include "controller/controller.hpp"

namespace lgsim {

enum class GroundSpeedSource { Truth, NoseWheel };

struct SensorSettings {
  bool ideal = true;                             ///< true: the model's own slip, speeds (spec 10); no other key applies
  GroundSpeedSource ground_speed = GroundSpeedSource::Truth;  ///< where the reference speed v comes from
  double wheel_speed_quantum_radps = 0.0;        ///< resolution of the wheel-speed sensors (main and nose) [rad/s], >= 0
  double wheel_speed_noise_radps = 0.0;          ///< standard deviation of their noise [rad/s], >= 0
  double ground_speed_noise_mps = 0.0;           ///< standard deviation of the reference-speed noise [m/s], >= 0
  double latency_s = 0.0;                        ///< measurement age when the controller reads it [s], >= 0
  std::uint64_t seed = 1;                        ///< noise seed: a run is reproducible from it
  // The brake pressure transducer (spec 11: standard on anti-skid valves; read by the ESO feed (c)). It applies
  // whether or not `ideal` is set: ideal measurement (spec 10) concerns the slip and the speeds.
  double pressure_lag_s = 0.002;                 ///< first-order lag of the transducer [s], >= 0
  double pressure_noise_Pa = 0.05e6;             ///< standard deviation of its noise [Pa], >= 0
  double pressure_quantum_Pa = 0.01e6;           ///< its resolution [Pa], >= 0
  void validate() const;
};

class SensorModel {
 public:
  explicit SensorModel(SensorSettings settings = {});
  /// Fresh state (noise generator re-seeded, latency buffer emptied).
  void reset();
  /// What the sensors report at truth.t_s; `nominal_radius_m` is the radius the anti-skid assumes.
  [[nodiscard]] WheelSensors measure(const PlantTruth& truth, double nominal_radius_m);
  [[nodiscard]] const SensorSettings& settings() const { return settings_; }

 private:
  [[nodiscard]] double wheelSpeed(double omega_radps);
  [[nodiscard]] double pressure(const PlantTruth& truth);

  SensorSettings settings_;
  std::mt19937_64 rng_;
  std::deque<std::pair<double, WheelSensors>> history_;  // (time taken, reading), for the latency
  // The transducer: its own noise stream (so that it leaves the wheel-speed noise as it was), its lag state.
  std::mt19937_64 pressure_rng_;
  double pressure_state_Pa_ = 0.0;
  double pressure_t_s_ = 0.0;
  double pressure_input_Pa_ = 0.0;  // the true pressure at the last reading
  bool pressure_started_ = false;
};

}  // namespace lgsim
