# Layer 4, scenarios: scenario.hpp (a scenario = a landing setup + a brake-system spec), io/ (the strict YAML
# reader and every file loader: scenario, aircraft, controller sections, ADRC gains files) and run/ (runner,
# metrics, outputs, tuning objective). run/ never includes io/: it works on loaded scenarios.
add_library(lgsim_scenarios STATIC
  io/strict_yaml.cpp
  io/aircraft_file.cpp
  io/adrc_gains_file.cpp
  io/controller_section.cpp
  io/controller_file.cpp
  io/scenario_file.cpp
  io/model_start_check.cpp
  io/sweep_vary.cpp
  io/validation_tolerances_file.cpp
  run/invariants.cpp
  run/friction_steps.cpp
  run/metrics.cpp
  run/output_folder.cpp
  run/run_output.cpp
  run/runner.cpp
  run/robustness_set.cpp
  run/robustness.cpp
  run/stability_grid.cpp
  run/timeseries_csv.cpp
  run/sweep.cpp
  run/tunable_controller.cpp
  run/tuning_objective.cpp
  run/validation.cpp
  run/validation_3d.cpp
  run/loads.cpp
)
lgsim_layer(lgsim_scenarios)
target_link_libraries(lgsim_scenarios PUBLIC lgsim_control yaml-cpp nlohmann_json::nlohmann_json)
