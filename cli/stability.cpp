#include "cli/stability.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/stability_grid.hpp"

namespace lgsim::cli {

CLI::App* addStabilityCommand(CLI::App& app, StabilityOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "stability",
      "linearised closed-loop eigenvalues of the ADRC (adrc or adrc_torque) with GAINS, 72..4 m/s on dry, wet, ice "
      "(exit 3: unstable)");
  cmd->add_option("gains", o.gains_file,
                  "ADRC gains or controller file (controller/gains/*.yaml, lgsim tune's best_gains.yaml or "
                  "best_controller.yaml of type adrc_torque)")
      ->required();
  cmd->add_option("--scenario", o.scenario, "scenario giving the aircraft, the plant and nominal valves, h");
  cmd->add_option("--set", o.overrides, "override a scenario key: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_flag("--at-slip-ref", o.at_slip_ref,
                "linearise at the controller's slip_ref (the equilibrium it holds) instead of the runway's peak slip");
  return cmd;
}

int runStabilityCommand(const StabilityOptions& o) {
  if (!std::filesystem::exists(o.gains_file)) throw InputError(o.gains_file + ": cannot open file");
  // A controller file names its type (absent: adrc, so a gains file is one); the paper form's gains file is read
  // as its gains_file (its form and compensation keys included), the torque form's keys as controller keys.
  std::vector<std::string> overrides = controllerFileOverrides(o.gains_file);
  if (overrides.front() == "controller.type=adrc") {
    overrides = {"controller.type=adrc", "controller.gains_file=" + std::filesystem::absolute(o.gains_file).string()};
  } else if (overrides.front() != "controller.type=adrc_torque") {
    throw InputError(o.gains_file + ": key 'type': lgsim stability linearises adrc and adrc_torque, not '" +
                     overrides.front().substr(std::string("controller.type=").size()) + "'");
  }
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  const Scenario sc = loadScenarioFile(o.scenario, overrides);
  const OperatingSlip at = o.at_slip_ref ? OperatingSlip::Reference : OperatingSlip::Peak;
  const ControllerParams& params = sc.brakes.controller.params;
  const auto* torque_form = std::get_if<AdrcTorqueParams>(&params);
  const StabilityReport r = torque_form ? stabilityGrid(sc, *torque_form, stabilitySpeedGrid(), at)
                                        : stabilityGrid(sc, std::get<AdrcParams>(params), stabilitySpeedGrid(), at);
  const EsoFeed feed = torque_form ? torque_form->eso_feed : std::get<AdrcParams>(params).eso_feed;

  std::printf("linearised %s loop (%s, h = %g ms, plant valve delay %d samples, lag %g ms; ESO feed %s)\n",
              torque_form ? "adrc_torque" : "ADRC", o.gains_file.c_str(), sc.brakes.controller.sample_time_s * 1e3,
              r.delay_samples, sc.setup.aircraft.brake.lag_s * 1e3, toString(feed));
  std::printf("operating point: slip %s, Fz quasi-static braking at mu(slip); |z|max and margin 1 - |z|max\n",
              o.at_slip_ref ? "slip_ref" : "lambda* of the runway");
  std::printf("%-6s %7s %8s %7s %10s %9s %8s %10s %9s\n", "runway", "v[m/s]", "Fz[kN]", "slip", "relaxed", "margin",
              "f[Hz]", "instant", "margin");
  for (const StabilityPoint& p : r.points)
    std::printf("%-6s %7.1f %8.2f %7.4f %10.6f %9.6f %8.1f %10.6f %9.6f%s\n", p.runway.c_str(), p.speed_mps,
                p.load_N / 1e3, p.slip, p.radius_relaxed, 1.0 - p.radius_relaxed, p.frequency_relaxed_Hz,
                p.radius_instantaneous, 1.0 - p.radius_instantaneous,
                (p.radius_relaxed >= 1.0 || p.radius_instantaneous >= 1.0) ? "  UNSTABLE" : "");
  std::printf("verdict: %s (largest |z| %.6f, margin %.6f)\n", r.stable() ? "stable at every point" : "UNSTABLE",
              r.worst_radius, 1.0 - r.worst_radius);
  return r.stable() ? 0 : kExitUnstable;
}

}  // namespace lgsim::cli
