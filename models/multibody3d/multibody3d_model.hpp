// The 3D landing-roll model (spec 12, `model: multibody3d`): the aircraft of landing_system_3d.hpp, its two main
// wheels braked through a two-channel BrakePort (channel 0 the left wheel, 1 the right) sampled by a Simbody
// PeriodicEventHandler at the port's period (sample and hold into each wheel's valve), the nose wheel castering or
// steered by the pilot law, Simbody's integrators restarted at every sample (the planar model's monolithic
// coupling; the multirate coupling is the planar model's only).
#pragma once

#include "models/landing_model.hpp"

namespace lgsim {

class Multibody3dModel final : public LandingModel {
 public:
  [[nodiscard]] std::string name() const override { return "multibody3d"; }
  using LandingModel::run;
  /// A ground start's trim at the initial speed (LandingModel::checkStart).
  void checkStart(const LandingSetup& setup) const override;
  /// Channel 0 the left main wheel, 1 the right.
  [[nodiscard]] int brakeChannels() const override { return 2; }
  /// Throws InputError for a port whose channelCount() is not 2, a touchdown start, or an aircraft without two
  /// braked main wheels.
  [[nodiscard]] RunRecord run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows,
                                ControlSink& samples) const override;
};

}  // namespace lgsim
