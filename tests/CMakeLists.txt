find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per concept; each links the core library.
function(lgsim_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lgsim_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGSIM_EXE="$<TARGET_FILE:lgsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

lgsim_test(test_pacejka)
lgsim_test(test_brake_actuator)
lgsim_test(test_ground_loads)
lgsim_test(test_reduced_model)
lgsim_test(test_oleo_strut)
lgsim_test(test_multibody_equilibrium)
lgsim_test(test_multibody_energy)
lgsim_test(test_multibody_vs_reduced)
