// The interface of the two landing-roll models (reduced: spec 3; multibody: spec 5).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gear_dynamics/errors.hpp"
#include "models/brake_port.hpp"
#include "models/landing_setup.hpp"
#include "models/output_sink.hpp"
#include "models/run_record.hpp"

namespace lgsim {

class LandingModel {
 public:
  virtual ~LandingModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Simulates the landing roll, braked through `brakes` (reset here), handing each time-series row to `rows` as
  /// it is computed (the record's `rows` stay empty). Throws SimulationError on numerical trouble, InputError
  /// when the setup asks for something this model cannot do.
  [[nodiscard]] virtual RunRecord run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows) const = 0;
  /// The same, keeping the rows in the record's `rows` (tests, short runs).
  [[nodiscard]] RunRecord run(const LandingSetup& setup, BrakePort& brakes) const;
};

/// The model names: "reduced", "multibody", "multibody3d" (spec 12; makeLandingModel says when a build lacks it).
[[nodiscard]] const std::vector<std::string>& modelNames();

/// "reduced" or "multibody"; InputError otherwise.
[[nodiscard]] std::unique_ptr<LandingModel> makeLandingModel(const std::string& name);

}  // namespace lgsim
