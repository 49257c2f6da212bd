# The lgsim executable: command-line parsing over the scenarios and render layers.
add_executable(lgsim main.cpp tune.cpp compare.cpp sweep.cpp validate.cpp loads.cpp robustness.cpp stability.cpp
               process_group.cpp interrupt.cpp checkpoint.cpp pso_checkpoint_json.cpp progress.cpp)
target_link_libraries(lgsim PRIVATE lgsim_scenarios lgsim_render CLI11::CLI11)
target_compile_options(lgsim PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(lgsim PRIVATE LGSIM_VERSION="${PROJECT_VERSION}")
# The executable lives at build/lgsim (README contract).
set_target_properties(lgsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# lgsim run --visualize: Debian's Simbody library (built without NDEBUG) spawns "simbody-visualizer_d" and
# looks for it first beside the executable; Debian ships the program as "simbody-visualizer". A link under the
# expected name beside build/lgsim lets the visualizer start.
find_program(LGSIM_SIMBODY_VISUALIZER simbody-visualizer
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/simbody/libexec /usr/libexec/simbody NO_DEFAULT_PATH)
if(LGSIM_SIMBODY_VISUALIZER)
  file(CREATE_LINK ${LGSIM_SIMBODY_VISUALIZER} ${PROJECT_BINARY_DIR}/simbody-visualizer_d SYMBOLIC)
  file(CREATE_LINK ${LGSIM_SIMBODY_VISUALIZER} ${PROJECT_BINARY_DIR}/simbody-visualizer SYMBOLIC)
endif()
# Optional: spreading sweep samples and tuning evaluations over processes (mpirun -np K build/lgsim ...).
if(LGSIM_WITH_MPI)
  target_link_libraries(lgsim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lgsim PRIVATE LGSIM_WITH_MPI=1)
endif()
