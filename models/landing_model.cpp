#include "models/landing_model.hpp"

#include "models/reduced_model.hpp"
#include "scenarios/strict_yaml.hpp"

namespace lgsim {

std::unique_ptr<LandingModel> makeLandingModel(const std::string& name) {
  if (name == "reduced") return std::make_unique<ReducedModel>();
  throw InputError("model '" + name + "' is not available in this build");
}

}  // namespace lgsim
