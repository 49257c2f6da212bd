target_sources(lgsim_core PRIVATE
  pacejka.cpp
  brake_actuator.cpp
  oleo_strut.cpp
)
