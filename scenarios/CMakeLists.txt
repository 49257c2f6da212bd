target_sources(lgsim_core PRIVATE
  strict_yaml.cpp
  scenario.cpp
  metrics.cpp
  physical_limit.cpp
  run_output.cpp
  runner.cpp
  tuning_objective.cpp
)
