#include "models/landing_model.hpp"

#include "models/multibody/multibody_model.hpp"
#include "models/multibody3d/multibody3d_model.hpp"
#include "models/reduced_model.hpp"

namespace lgsim {

RunRecord LandingModel::run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows) const {
  std::vector<ControlSample> samples;
  ControlSamplesInMemory kept(samples);
  RunRecord rec = run(setup, brakes, rows, kept);
  rec.control = std::move(samples);
  return rec;
}

RunRecord LandingModel::run(const LandingSetup& setup, BrakePort& brakes) const {
  std::vector<OutputRow> rows;
  RowsInMemory sink(rows);
  RunRecord rec = run(setup, brakes, sink);
  rec.rows = std::move(rows);
  return rec;
}

std::unique_ptr<LandingModel> makeLandingModel(const std::string& name) {
  if (name == "reduced") return std::make_unique<ReducedModel>();
  if (name == "multibody") return std::make_unique<MultibodyModel>();
  if (name == "multibody3d") return std::make_unique<Multibody3dModel>();
  throw InputError("model '" + name + "' is not available in this build");
}

}  // namespace lgsim
