// A controller file: a YAML mapping of one controller's `controller:` keys (README "Writing a scenario",
// controller keys by type), with `type` (absent: adrc, so an ADRC gains file such as lgsim tune's
// best_gains.yaml is a controller file too). `lgsim tune --controller pbm|pid|linear_adrc` writes one
// (best_controller.yaml); `lgsim run --controller-file F` and `lgsim robustness --controller-file F` read it.
// It is applied as `--set controller.KEY=VALUE` overrides over the scenario's own controller section, so every
// value is checked by the scenario loader like any other input.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "controller/controller_config.hpp"

namespace lgsim {

/// The file as overrides: controller.type=TYPE first, then one controller.KEY=VALUE per key in file order (a
/// relative gains_file made absolute from the file's folder). Throws InputError naming the file, line and key
/// for a missing file, a non-mapping, or a value that is not a scalar.
[[nodiscard]] std::vector<std::string> controllerFileOverrides(const std::string& file);
/// As above, of the file already loaded as `root` (loadYamlFile(file)): for a caller that also reads the file's
/// keys itself, so that the file is read once.
[[nodiscard]] std::vector<std::string> controllerFileOverrides(const YAML::Node& root, const std::string& file);

/// Writes a controller file (atomically) of every parameter of a pbm, pid, ladrc or adrc controller (adrc: the
/// gains-file format, writeAdrcGainsFile), numbers to round-trip precision, an optional comment line at the
/// top. Throws std::invalid_argument for another type.
void writeControllerFile(const std::string& file, const ControllerParams& params, const std::string& comment = "");
/// As above, and for a type other than adrc (whose gains-file format has no such keys) also the shared keys of
/// `config` that differ from their defaults (slip_ref, slip_ref_taper_speed_mps, wheel_radius_m), so that the
/// file runs as it was tuned.
void writeControllerFile(const std::string& file, const ControllerParams& params, const ControllerConfig& config,
                         const std::string& comment);

}  // namespace lgsim
