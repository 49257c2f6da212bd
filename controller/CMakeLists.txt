target_sources(lgsim_core PRIVATE
  anti_skid.cpp
  basic_controllers.cpp
  controller_factory.cpp
)
