// Builds a controller from a scenario's `controller:` section.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "controller/controller.hpp"
#include "scenarios/strict_yaml.hpp"

namespace lgsim {

/// A scenario's controller section, parsed only as far as every controller shares.
struct ControllerSpec {
  std::string type = "oracle";  ///< one of controllerTypes()
  double sample_time_s = 0.001; ///< h [s]
  double slip_ref = 0.10;       ///< lambda_ref [-]
  YAML::Node section;           ///< the whole section, for the type's own keys
  std::shared_ptr<const YamlSource> source;
  std::string path = "controller";
};

/// The known `controller.type` names.
[[nodiscard]] const std::vector<std::string>& controllerTypes();

/// Parses the shared keys (type, sample_time_s, slip_ref) of a controller section.
[[nodiscard]] ControllerSpec readControllerSpec(YamlMap section);

/// Builds the controller; parses and checks the type's own keys (unknown keys are an InputError).
[[nodiscard]] std::unique_ptr<Controller> makeController(const ControllerSpec& spec, const ControllerContext& ctx);

}  // namespace lgsim
