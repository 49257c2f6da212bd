find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per concept; each links the top library layer (lgsim_scenarios, and through it every layer
# below). Physics tests build their set-ups in code (support/setups.hpp); only test_shipped_scenarios runs the
# shipped scenario files, and the input tests write their own.
function(lgsim_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lgsim_scenarios GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGSIM_EXE="$<TARGET_FILE:lgsim>")
  add_dependencies(${name} lgsim)  # the input and tuning suites run the executable
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

lgsim_test(test_pacejka)
lgsim_test(test_tire_lateral)
lgsim_test(test_pilot_steering)
lgsim_test(test_brake_channels)
lgsim_test(test_brake_actuator)
lgsim_test(test_ground_loads)
lgsim_test(test_reduced_model)
lgsim_test(test_pso)
lgsim_test(test_scenario_input)
lgsim_test(test_tuning)
lgsim_test(test_adrc_laws)
lgsim_test(test_adrc_gains_file)
lgsim_test(test_adrc_closed_loop)
lgsim_test(test_linear_adrc)
lgsim_test(test_sensors)
lgsim_test(test_anti_skid)
lgsim_test(test_oleo_strut)
lgsim_test(test_multibody_equilibrium)
lgsim_test(test_multibody_energy)
lgsim_test(test_multibody_vs_reduced)
lgsim_test(test_multibody_force_elements)
lgsim_test(test_gear_drop)
lgsim_test(test_wheel_spin_submodel)
lgsim_test(test_low_speed_tire)
lgsim_test(test_touchdown)
lgsim_test(test_metrics)
lgsim_test(test_shipped_scenarios)
lgsim_test(test_input_reliability)
lgsim_test(test_documentation)
lgsim_test(test_run_invariants)
lgsim_test(test_random_scenarios)
lgsim_test(test_determinism)
lgsim_test(test_resume)
lgsim_test(test_tune_presets)
lgsim_test(test_progress_budget)
lgsim_test(test_output_streaming)
lgsim_test(test_metrics_streaming)

# The layering rule of docs/architecture.md: no file includes a header of a higher layer.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh)

# Replays of the fuzz targets' regression corpus (tests/fuzz/).
add_subdirectory(fuzz)
lgsim_test(test_sweep)
lgsim_test(test_robustness)
lgsim_test(test_tuning_batch)
lgsim_test(test_validation)
lgsim_test(test_loads)
lgsim_test(test_friction_steps)
lgsim_test(test_stability)
lgsim_test(test_pressure_feed)

# With MPI: mpirun -np 2 gives the single-process outputs of a small sweep and a small tuning run.
if(LGSIM_WITH_MPI)
  add_test(NAME mpi_equivalence
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equivalence.sh $<TARGET_FILE:lgsim> ${MPIEXEC_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi_equivalence PROPERTIES TIMEOUT 300)
endif()
lgsim_test(test_multibody3d)
