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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Simbody REQUIRED)
find_package(Threads REQUIRED)

# One library holds every model, law, controller and the scenario runner; the executable and the
# tests link it. Each folder lists its own sources in its CMakeLists.txt.
add_library(lgsim_core STATIC)
target_include_directories(lgsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(lgsim_core PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(lgsim_core PUBLIC
  Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Boost::headers
  ${Simbody_LIBRARIES} Threads::Threads)
target_include_directories(lgsim_core SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_compile_definitions(lgsim_core PUBLIC LGSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(gear_dynamics)
add_subdirectory(models)
add_subdirectory(controller)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(cli)

if(LGSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LGSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
