// `lgsim tune`: PSO tuning of the ADRC gains (spec 7, the paper's section 4.2).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lgsim::cli {

/// The options' defaults are those of `--preset default`, the set-up that produced the shipped gains
/// (controller/gains/adrc_default.yaml; README "Tuning the ADRC"); `--preset paper` replaces every one that is not
/// given on the command line by the paper's literal set-up (Table 3 bounds, printed compensation, ITAE, 50 x 50).
struct TuneOptions {
  bool progress = false;  ///< --progress: the progress line also when stderr is not a terminal
  std::string scenario;
  std::vector<std::string> more_scenarios;
  std::string preset = "default";
  std::string algorithm = "improved";
  int particles = 30;
  int iterations = 30;
  unsigned long long seed = 1;
  int threads = 0;
  std::string model;  // empty: each scenario's own
  std::vector<std::string> overrides;  // --set, applied to every scenario (after the preset's)
  std::vector<std::string> preset_overrides;  // the preset's --set, before the user's (filled by applyTunePreset)
  bool both_tire_laws = true;  // each reduced-model scenario with instantaneous and relaxed slip
  std::vector<std::string> valve_variants;  // "delay_s:lag_s": each scenario also with this plant valve
  std::string fitness = "iae";
  std::string combine = "sum";
  std::string bounds = "wide";
  std::string compensation;  // empty: printed for table3 bounds, canonical for wide
  double skid_penalty = 1.0;
  double lock_penalty = 10.0;
  double recovery_penalty = 10.0;
  double stability_penalty = 0.0;  // --stability-penalty (adrc, adrc_torque): step of the linearised-stability term, 0 = off
  double stability_margin = 0.01;   // --stability-margin: required 1 - |z|max over the `lgsim stability` grid
  bool stability_valve_corners = false;  // --stability-valve-corners: the grid also over spec 11's valve box
  std::string base_gains;
  std::string refine_around;  // --refine-around FILE: a controller file whose tuned values centre a narrow box
  double refine_span = 0.3;   // --refine-span: the box's half-width [decades of each tuned parameter]
  bool refine_span_given = false;  // --refine-span on the command line (it only applies with --refine-around)
  std::string out_dir;
  std::string resume_dir;  // --resume DIR: continue the interrupted run whose --out was DIR
  bool compare_algorithms = false;
  int seeds = 10;
  bool seeds_given = false;  // --seeds on the command line (it only applies with --compare-algorithms)
  bool plot = false;  // --plot: convergence figures and DIR/report.html
  std::vector<std::string> given;  // the options given on the command line ("--bounds", ...), which a preset keeps
  std::string command_line;  // the whole command as typed (for the "to continue" line)
  // Issue 10: which controller is tuned, and the robustness term over fixed perturbed plants of spec 11.
  std::string controller = "adrc";  // adrc | pbm | pid | linear_adrc (scenarios/run/tunable_controller.hpp)
  bool bounds_given = false;        // --bounds on the command line (only the ADRC has table3)
  std::size_t robust_samples = 0;   // K: each candidate also on robustness samples 0..K-1
  unsigned long long robust_seed = 1;
  std::string robust_combine = "mean";  // mean | worst over the K plants, added to the nominal fitness
};

/// The preset's values for every option not in options.given ("default" keeps the defaults above and adds its
/// low-speed --set overrides; "paper" sets the paper's). InputError for an unknown preset.
void applyTunePreset(TuneOptions& options);

/// Adds the subcommand to the app; returns it.
CLI::App* addTuneCommand(CLI::App& app, TuneOptions& options);

/// Runs it. Throws InputError for bad input.
int runTuneCommand(const TuneOptions& options);

}  // namespace lgsim::cli
