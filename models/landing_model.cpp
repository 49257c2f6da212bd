#include "models/landing_model.hpp"

#include "models/multibody/multibody_model.hpp"
#include "models/reduced_model.hpp"

namespace lgsim {

const std::vector<std::string>& modelNames() {
  static const std::vector<std::string> names = {"reduced", "multibody"};
  return names;
}

const std::vector<std::string>& reducedIntegratorNames() {
  static const std::vector<std::string> names = {"dopri5", "bs3"};
  return names;
}

const std::vector<std::string>& multibodyIntegratorNames() {
  static const std::vector<std::string> names = {"rk_merson", "rk2", "rk3", "rk_feldberg", "semi_explicit_euler2",
                                                 "verlet", "cpodes", "explicit_euler", "semi_explicit_euler"};
  return names;
}

std::unique_ptr<LandingModel> makeLandingModel(const std::string& name) {
  if (name == "reduced") return std::make_unique<ReducedModel>();
  if (name == "multibody") return std::make_unique<MultibodyModel>();
  throw InputError("model '" + name + "' is not available in this build");
}

}  // namespace lgsim
