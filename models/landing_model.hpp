// The interface of the two landing-roll models (reduced: spec 3; multibody: spec 5).
#pragma once

#include <memory>
#include <string>

#include "controller/anti_skid.hpp"
#include "models/run_record.hpp"

namespace lgsim {

struct Scenario;

/// Numerical trouble during a run (NaN, integrator failure): the CLI exits with code 1.
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& m) : std::runtime_error(m) {}
};

class LandingModel {
 public:
  virtual ~LandingModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Simulates the scenario's landing roll with the given brake system (already built, reset here).
  /// Throws SimulationError on numerical trouble.
  [[nodiscard]] virtual RunRecord run(const Scenario& scenario, AntiSkidBrakeSystem& brakes) const = 0;
};

/// "reduced" or "multibody".
[[nodiscard]] std::unique_ptr<LandingModel> makeLandingModel(const std::string& name);

}  // namespace lgsim
