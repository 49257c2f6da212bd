target_sources(lgsim_core PRIVATE
  adrc.cpp
  adrc_gains_file.cpp
  adrc_laws.cpp
  anti_skid.cpp
  basic_controllers.cpp
  controller_factory.cpp
  linear_adrc.cpp
  pbm.cpp
  pid.cpp
  sensors.cpp
  valve_model.cpp
)
add_subdirectory(tuning)
target_link_libraries(lgsim_core PUBLIC lgsim_tuning)
