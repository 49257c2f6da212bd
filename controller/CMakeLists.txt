# Layer 3, control: the controller interface, the controllers, sensors, the anti-skid logic (the models'
# brake port) and the one brake-system assembler; tuning/ holds the particle swarm. No YAML, no JSON.
add_subdirectory(tuning)
add_library(lgsim_control STATIC
  adrc.cpp
  adrc_linearisation.cpp
  adrc_torque.cpp
  adrc_torque_linearisation.cpp
  adrc_laws.cpp
  anti_skid.cpp
  basic_controllers.cpp
  brake_system.cpp
  channel_combiner.cpp
  channelled_brake_system.cpp
  linear_adrc.cpp
  pbm.cpp
  pid.cpp
  sensors.cpp
  valve_model.cpp
)
lgsim_layer(lgsim_control)
target_link_libraries(lgsim_control PUBLIC lgsim_models lgsim_tuning)
