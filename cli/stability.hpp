// `lgsim stability GAINS [--scenario S]`: the linearised closed loop of the ADRC with these gains over speeds
// 72..4 m/s on dry, wet and ice (scenarios/run/stability_grid.hpp). Exit 0 stable at every point, 3 unstable.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

struct StabilityOptions {
  std::string gains_file;
  std::string scenario = "scenarios/paper_mixed_runway.yaml";
  std::vector<std::string> overrides;
  bool at_slip_ref = false;  // linearise at slip_ref instead of the runway's lambda*
  bool valve_corners = false;  // also over spec 11's valve box (robustnessValveCorners)
};

inline constexpr int kExitUnstable = 3;

CLI::App* addStabilityCommand(CLI::App& app, StabilityOptions& options);
int runStabilityCommand(const StabilityOptions& options);

}  // namespace lgsim::cli
