// The interface of the two landing-roll models (reduced: spec 3; multibody: spec 5).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gear_dynamics/errors.hpp"
#include "models/brake_port.hpp"
#include "models/control_sink.hpp"
#include "models/landing_setup.hpp"
#include "models/output_sink.hpp"
#include "models/run_record.hpp"

namespace lgsim {

class LandingModel {
 public:
  virtual ~LandingModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Simulates the landing roll, braked through `brakes` (reset here), handing each time-series row to `rows` and
  /// each controller sample to `samples` as it is computed (the record's `rows` and `control` stay empty, so memory
  /// does not grow with simulated time). Throws SimulationError on numerical trouble, InputError when the setup
  /// asks for something this model cannot do.
  [[nodiscard]] virtual RunRecord run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows,
                                      ControlSink& samples) const = 0;
  /// Throws InputError when this model has no state to start `setup` from: the multibody models' ground start is a
  /// quasi-static trim, which some accepted data leave without an equilibrium (models/trim_newton.hpp). The scenario
  /// loader calls it, so such a file is bad input before anything runs. The reduced model has no such state.
  virtual void checkStart(const LandingSetup& setup) const { (void)setup; }
  /// The brake channels the model brakes apart: the BrakePort::channelCount() its port must have (the planar models
  /// brake every main wheel alike through one; the 3D model its left and right wheels through one each).
  [[nodiscard]] virtual int brakeChannels() const { return 1; }
  /// The same, keeping the controller samples in the record's `control`.
  [[nodiscard]] RunRecord run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows) const;
  /// The same, keeping the rows in `rows` and the samples in `control` (tests, short runs).
  [[nodiscard]] RunRecord run(const LandingSetup& setup, BrakePort& brakes) const;
};

/// The model names: "reduced", "multibody", "multibody3d" (spec 12; makeLandingModel says when a build lacks it).
[[nodiscard]] const std::vector<std::string>& modelNames();

/// "reduced" or "multibody"; InputError otherwise.
[[nodiscard]] std::unique_ptr<LandingModel> makeLandingModel(const std::string& name);

}  // namespace lgsim
