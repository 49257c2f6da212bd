// ADRC parameters in YAML: the keys of a scenario's `controller:` section (type adrc) and of a gains
// file (`controller.gains_file: path.yaml`, the format the PSO writes as best_gains.yaml).
// A gains file is a mapping with any of the keys below; unknown keys are an error:
//   r0, h0_s, delta, alpha1, alpha2, beta01, beta02, beta03, k1, k2,
//   b0_mode (scheduled|constant), b0_speed_mps, compensation (canonical|printed),
//   eso_feed (valve_model|saturated_rate|measured_pressure), measurement_td_h0_s, measurement_td_r0,
//   measurement_td_speed_mps
// The compensation key says in which form k1, k2 are meant (spec 6 step 4).
#pragma once

#include <string>

#include "controller/adrc.hpp"
#include "scenarios/io/strict_yaml.hpp"

namespace lgsim {

/// Reads the ADRC keys present in `m` over `base` (keys absent keep base's value). Does not finish() m.
/// Throws InputError located at the key.
[[nodiscard]] AdrcParams readAdrcParams(YamlMap& m, AdrcParams base);
/// The TD and fal shape keys both ADRC forms take (r0, h0_s, delta, alpha1, alpha2), each kept when absent.
void readAdrcShapeKeys(YamlMap& m, double& r0, double& h0_s, double& delta, double& alpha1, double& alpha2);

/// Loads a gains file over `base`, strictly. Throws InputError naming file, line and key.
[[nodiscard]] AdrcParams loadAdrcGainsFile(const std::string& file, const AdrcParams& base);

/// Writes every ADRC parameter as a gains file (atomically: a temporary file renamed), with an optional
/// comment line at the top (e.g. how the gains were found).
void writeAdrcGainsFile(const std::string& file, const AdrcParams& p, const std::string& comment = "");

}  // namespace lgsim
