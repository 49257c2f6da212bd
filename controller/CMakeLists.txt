target_sources(lgsim_core PRIVATE
  basic_controllers.cpp
  controller_factory.cpp
)
