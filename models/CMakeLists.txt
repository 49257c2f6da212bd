target_sources(lgsim_core PRIVATE
  param_check.cpp
  aircraft.cpp
  ground_loads.cpp
  runway.cpp
  reduced_model.cpp
  landing_model.cpp
)
add_subdirectory(multibody)
