// The port through which a landing-roll model is braked: the model samples it at its period with the plant's
// true state and applies the pressure command it returns until the next sample (sample and hold, spec 5, 6).
// The anti-skid brake system (controller/anti_skid.hpp) implements it; the models know only this interface.
#pragma once

#include <string>
#include <vector>

#include "models/runway.hpp"

namespace lgsim {

/// The channels of a port that brakes wheels apart (spec 12): 0 the left main wheel, 1 the right one.
inline constexpr int kLeftChannel = 0;
inline constexpr int kRightChannel = 1;
/// The one channel of the planar models, which stands for both main wheels lumped on the centreline (spec 10).
inline constexpr int kLumpedChannel = -1;
/// The runway side a channel's wheel rolls on: the right side for kRightChannel, else the left (the lumped channel's
/// runway is the same on both sides: Runway::isSplit() is false on every runway a planar model accepts).
[[nodiscard]] inline RunwaySide channelRunwaySide(int channel) {
  return channel == kRightChannel ? RunwaySide::Right : RunwaySide::Left;
}
/// "left", "right", or "channel<i>" beyond them: the suffix of a channel's own counters.
[[nodiscard]] inline std::string channelName(int channel) {
  return channel == kLeftChannel ? "left" : channel == kRightChannel ? "right" : "channel" + std::to_string(channel);
}

/// The model's true state at a sample. The anti-skid's sensor models turn it into measurements; only a
/// controller that declares it reads the plant (the oracle, controller/controller.hpp) sees it whole.
struct PlantTruth {
  double t_s = 0.0;                    ///< time [s]
  double wheel_x_m = 0.0;              ///< runway distance of the braked wheel's contact [m]
  double speed_mps = 0.0;              ///< hub speed along the runway [m/s]
  double wheel_omega_radps = 0.0;      ///< braked wheel's spin rate [rad/s]
  double rolling_radius_m = 0.0;       ///< R: loaded radius [m]
  double main_load_per_wheel_N = 0.0;  ///< Fz on one braked wheel [N]
  double slip = 0.0;                   ///< the tire element's kinematic slip [-]
  double brake_pressure_Pa = 0.0;      ///< actuator pressure [Pa] (a controller sees it only through the pressure transducer model)
  double force_slip = 0.0;             ///< the slip the tire's friction is taken at (kappa, or the kinematic slip) [-]
  double friction_coefficient = 0.0;   ///< mu at force_slip on the runway under the braked wheel [-]
  double nose_wheel_omega_radps = 0.0; ///< the free (unbraked) nose wheel's spin rate [rad/s]
  double nose_wheel_radius_m = 0.0;    ///< its rolling radius [m]
  const Runway* runway = nullptr;      ///< the runway (for a controller that knows it)
};

/// A named count of events of the port's own logic (the anti-skid's locked-wheel releases, say). The models
/// never read it; whoever ran the model reads it after the run (scenarios/run/runner.cpp puts it in the summary).
struct BrakePortCounter {
  std::string name;  ///< a summary key: stem, no unit (a count)
  long count = 0;
};

/// A named time of the port's own logic (how long the locked-wheel protection held a release, say), read like
/// the counters.
struct BrakePortDuration {
  std::string name;  ///< a summary key: stem_s
  double seconds = 0.0;
};

class BrakePort {
 public:
  virtual ~BrakePort() = default;
  /// h: the period at which the model samples the port [s].
  [[nodiscard]] virtual double samplePeriod() const = 0;
  /// Fresh state before the first sample. `wheels_rolling`: false for touchdown starts (brakes held until spin-up).
  virtual void reset(const PlantTruth& truth, double pilot_pressure_Pa, bool wheels_rolling) = 0;
  /// One sample at truth.t_s: the command pressure to hold until the next sample [Pa].
  [[nodiscard]] virtual double sample(const PlantTruth& truth, double pilot_pressure_Pa) = 0;
  /// True once the brakes are armed (after any touchdown protection) and the anti-skid is active at this
  /// ground speed: the samples the metrics of spec 8 count as braking.
  [[nodiscard]] virtual bool isBraking(double ground_speed_mps) const = 0;
  /// True once the brakes are armed (brake application).
  [[nodiscard]] virtual bool isArmed() const = 0;
  // --- several braked wheels commanded apart (the 3D model's left and right main wheels, spec 12) ---
  /// How many braked wheels the port commands apart: 1 for the planar models' lumped main gear (the default);
  /// the 3D model asks for 2 (channel 0 the left main wheel, 1 the right) and refuses a port with another count.
  [[nodiscard]] virtual int channelCount() const { return 1; }
  /// reset() for every channel: truths[i] is channel i's wheel. The default serves a one-channel port.
  virtual void resetChannels(const std::vector<PlantTruth>& truths, double pilot_pressure_Pa, bool wheels_rolling) {
    reset(truths.at(0), pilot_pressure_Pa, wheels_rolling);
  }
  /// One sample of every channel: truths[i] is channel i's wheel; returns one command per channel, held until
  /// the next sample [Pa]. The default serves a one-channel port.
  [[nodiscard]] virtual std::vector<double> sampleChannels(const std::vector<PlantTruth>& truths,
                                                           double pilot_pressure_Pa) {
    return {sample(truths.at(0), pilot_pressure_Pa)};
  }
  /// The port's event counts since reset(), for the run's summary; none by default.
  [[nodiscard]] virtual std::vector<BrakePortCounter> counters() const { return {}; }
  /// The port's accumulated times since reset(), for the run's summary; none by default.
  [[nodiscard]] virtual std::vector<BrakePortDuration> durations() const { return {}; }
};

}  // namespace lgsim
