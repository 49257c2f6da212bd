target_sources(lgsim_core PRIVATE
  force_elements.cpp
  landing_system.cpp
  multibody_model.cpp
)
