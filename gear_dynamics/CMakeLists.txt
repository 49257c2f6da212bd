# Layer 1, the laws: pure functions and parameter structs (Pacejka, tire, strut, brake, wheel), the error types
# and the range check. Depends on the standard library only.
add_library(lgsim_laws STATIC
  param_check.cpp
  pacejka.cpp
  brake_actuator.cpp
  oleo_strut.cpp
  tire_radial.cpp
  tire_lateral.cpp
  pilot_steering.cpp
  wheel_brake.cpp
  release_bound.cpp
)
lgsim_layer(lgsim_laws)
