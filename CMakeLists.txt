cmake_minimum_required(VERSION 3.25)
project(lgsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LGSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LGSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LGSIM_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Simbody REQUIRED)
find_package(Threads REQUIRED)
# MPI (Open MPI from Debian: openmpi-bin, libopenmpi-dev) for `mpirun -np K build/lgsim sweep|tune`: on by default
# when found; the build works without it (one process, threads only).
find_package(MPI COMPONENTS CXX QUIET)
option(LGSIM_WITH_MPI "Spread sweep samples and tuning evaluations over MPI processes" ${MPI_CXX_FOUND})
if(LGSIM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "LGSIM_WITH_MPI=ON but no MPI was found (install openmpi-bin and libopenmpi-dev)")
endif()
message(STATUS "lgsim: MPI ${LGSIM_WITH_MPI}")

# One static library per layer, linked in one direction only (docs/architecture.md):
#   lgsim_laws (gear_dynamics/) -> lgsim_models (models/) -> lgsim_control (controller/, controller/tuning/)
#   -> lgsim_scenarios (scenarios/) -> lgsim_render (render/) and the lgsim executable (cli/).
# Each layer's CMakeLists.txt links only the layer below it; scripts/check_layers.sh (run by the test suite)
# fails when a file includes a header of a higher layer.
function(lgsim_layer target)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(${target} PUBLIC LGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(LGSIM_FUZZ)
  # Only the fuzz targets: the input paths compiled with clang's instrumentation (Simbody's headers do not
  # compile with clang and libstdc++ 12, and the loaders do not need the models).
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(gear_dynamics)
add_subdirectory(models)
add_subdirectory(controller)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(cli)

if(LGSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/render)
endif()
if(LGSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
