#include "cli/stability.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/controller_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/io/strict_yaml.hpp"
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
  cmd->add_flag("--valve-corners", o.valve_corners,
                "also linearise with the plant's valve at each of 12 edges of spec 11's box (delay 3/10 ms, lag "
                "10/20/30 ms, Kb x0.8/1.2, sensor latency 2 ms); the verdict covers them all");
  return cmd;
}

int runStabilityCommand(const StabilityOptions& o) {
  if (!std::filesystem::exists(o.gains_file)) throw InputError(o.gains_file + ": cannot open file");
  // A controller file names its type (absent: adrc, so a gains file is one); the paper form's gains file is read
  // as its gains_file (its form and compensation keys included), the torque form's keys as controller keys.
  // Read once: the overrides and whether the file names its type come from the same text.
  const YAML::Node file = loadYamlFile(o.gains_file);
  std::vector<std::string> overrides = controllerFileOverrides(file, o.gains_file);
  const bool names_its_type = file["type"].IsDefined();
  if (overrides.front() == "controller.type=adrc" && !names_its_type) {
    overrides = {"controller.type=adrc", "controller.gains_file=" + std::filesystem::absolute(o.gains_file).string()};
  } else if (overrides.front() != "controller.type=adrc_torque" && overrides.front() != "controller.type=adrc") {
    throw InputError(o.gains_file + ": key 'type': lgsim stability linearises adrc and adrc_torque, not '" +
                     overrides.front().substr(std::string("controller.type=").size()) + "'");
  }
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  const Scenario sc = loadScenarioFile(o.scenario, overrides);
  const OperatingSlip at = o.at_slip_ref ? OperatingSlip::Reference : OperatingSlip::Peak;
  const ControllerParams& params = sc.brakes.controller.params;
  const auto* torque_form = std::get_if<AdrcTorqueParams>(&params);
  const LoopLinearisation loop = loopLinearisationFor(params);
  const StabilityReport r = stabilityGrid(sc, loop, stabilitySpeedGrid(), at);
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
  double worst = r.worst_radius;
  if (o.valve_corners) {
    std::vector<double> per_corner;
    worst = stabilityOverValveCorners(sc, loop, stabilitySpeedGrid(), at, &per_corner).worst_radius;
    const std::vector<ValveCorner> corners = robustnessValveCorners();
    std::printf("the plant's valve at the edges of spec 11's box (the controller keeps its nominal models):\n");
    std::printf("%9s %7s %6s %11s %10s %9s\n", "delay[ms]", "lag[ms]", "Kb[x]", "latency[ms]", "|z|max", "margin");
    for (std::size_t i = 0; i < corners.size(); ++i)
      std::printf("%9.1f %7.1f %6.2f %11.1f %10.6f %9.6f%s\n", corners[i].delay_s * 1e3, corners[i].lag_s * 1e3,
                  corners[i].torque_gain_scale, corners[i].sensor_latency_s * 1e3, per_corner[i], 1.0 - per_corner[i],
                  per_corner[i] >= 1.0 ? "  UNSTABLE" : "");
  }
  const bool stable = worst < 1.0;
  std::printf("verdict: %s (largest |z| %.6f, margin %.6f)\n",
              stable ? (o.valve_corners ? "stable at every point and corner" : "stable at every point") : "UNSTABLE",
              worst, 1.0 - worst);
  return stable ? 0 : kExitUnstable;
}

}  // namespace lgsim::cli
