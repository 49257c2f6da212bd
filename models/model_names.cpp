// The names a scenario may give for a model and a multibody integrator, apart from the models themselves, so that
// the file loaders (and the fuzz targets, built without Simbody) need not link the models.
#include "models/landing_model.hpp"

namespace lgsim {

const std::vector<std::string>& modelNames() {
  static const std::vector<std::string> names = {"reduced", "multibody", "multibody3d"};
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

}  // namespace lgsim
