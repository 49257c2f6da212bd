target_sources(lgsim_core PRIVATE
  anti_skid.cpp
  basic_controllers.cpp
  controller_factory.cpp
)
add_subdirectory(tuning)
target_link_libraries(lgsim_core PUBLIC lgsim_tuning)
