#include "scenarios/io/model_start_check.hpp"

#include "models/landing_model.hpp"

namespace lgsim {

void checkModelStart(const Scenario& sc) { makeLandingModel(sc.model)->checkStart(sc.setup); }

}  // namespace lgsim
