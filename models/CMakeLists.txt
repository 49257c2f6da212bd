target_sources(lgsim_core PRIVATE
  aircraft.cpp
  ground_loads.cpp
  runway.cpp
  reduced_model.cpp
)
