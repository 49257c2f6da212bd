# Particle swarm tuning: Simbody-free, depends on the standard library and Threads only.
find_package(Threads REQUIRED)

add_library(lgsim_tuning STATIC
  pso_bounds.cpp
  pso_laws.cpp
  pso.cpp
  pso_comparison.cpp
  thread_pool.cpp
)
# Headers are included as "controller/tuning/...", from the repository root.
target_include_directories(lgsim_tuning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_compile_features(lgsim_tuning PUBLIC cxx_std_20)
target_compile_options(lgsim_tuning PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(lgsim_tuning PUBLIC Threads::Threads)
