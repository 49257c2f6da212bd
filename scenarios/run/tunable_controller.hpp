// Which parameters `lgsim tune --controller NAME` searches for each controller, and the box it searches
// (issue 10, "a fair comparison": the baselines tuned with the same PSO, budget, scenarios and robustness term as
// the ADRC). Every box is in log10 of the parameter (several decades around the values that work on this plant,
// as for the ADRC's "wide" box): these are gains whose useful values span orders of magnitude.
//   adrc        k1, k2, beta01, beta02, beta03 (the ADRC's five gains; the "wide" box of adrcTuningBounds)
//   pbm         kp_Pa_per_mps 1e4-1e8, kd_Pa_s_per_mps 1e2-1e6, bias_drop_Pa_per_m 1e4-1e8,
//               bias_creep_Pa_s 1e5-1e8 (initial_bias_fraction kept)
//   pid         kp_Pa 1e5-1e9, ki_Pa_per_s 1e6-1e10, kd_Pa_s 1e1-1e6
//   linear_adrc observer_bandwidth_radps 50-5000, controller_bandwidth_radps 5-500 (type ladrc; b0 mode kept)
//   adrc_torque k1 0.5-500, k2 1e-4-1, beta01 50-5000, beta02 1e2-1e6 (TD, fal shape and feed kept)
// The other parameters of each controller are the scenario's.
#pragma once

#include <string>
#include <vector>

#include "controller/controller_config.hpp"
#include "controller/tuning/pso_bounds.hpp"

namespace lgsim {

/// One tuned parameter: its controller-section key and its search interval in its own unit.
struct TunableParameter {
  std::string key;
  double lower = 0.0;
  double upper = 0.0;
};

/// The --controller names: adrc, pbm, pid, linear_adrc, adrc_torque.
[[nodiscard]] const std::vector<std::string>& tunableControllerNames();
/// The controller.type of a --controller name (linear_adrc -> ladrc); throws std::invalid_argument otherwise.
[[nodiscard]] std::string tunableControllerType(const std::string& name);
/// Whether a controller.type can be tuned.
[[nodiscard]] bool isTunableControllerType(const std::string& type);

/// The tuned parameters of a controller.type, in the order of the tuned vector.
[[nodiscard]] const std::vector<TunableParameter>& tunableParameters(const std::string& type);
/// The PSO box: log10 of each interval, at most a quarter of a decade per move.
[[nodiscard]] PsoBounds tunableLogBounds(const std::string& type);

/// The tuned parameters' values in params (in tunableParameters order).
[[nodiscard]] std::vector<double> tunableValues(const ControllerParams& params);
/// params with the tuned parameters replaced (values in their own units; throws std::invalid_argument for a
/// vector of the wrong size or a type that is not tunable).
[[nodiscard]] ControllerParams withTunableValues(const ControllerParams& params, const std::vector<double>& values);

}  // namespace lgsim
