# Layer 2, the models: aircraft parameters as plain data, runway, gear loads (Eqs. 2-3), the physical limit,
# the landing setup and brake port, the reduced model, the planar multibody model and the 3D
# multibody model (Simbody). Links the laws only.
add_library(lgsim_models STATIC
  aircraft.cpp
  ground_loads.cpp
  runway.cpp
  physical_limit.cpp
  reduced_model.cpp
  landing_model.cpp
  model_names.cpp
  progress_budget.cpp
  multibody/force_elements.cpp
  multibody/landing_system.cpp
  multibody/multibody_model.cpp
  multibody3d/force_elements_3d.cpp
  multibody3d/landing_system_3d.cpp
  multibody3d/multibody3d_model.cpp
)
lgsim_layer(lgsim_models)
target_link_libraries(lgsim_models PUBLIC lgsim_laws Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers
  ${Simbody_LIBRARIES})
target_include_directories(lgsim_models SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
