# Fuzzing (issue "Reliability"): four libFuzzer targets over the input paths (scenario file, aircraft file, ADRC
# gains file, --set overrides). The ordinary build replays each target's regression corpus (corpus/<target>/) with
# replay_main.cpp; with clang and -DLGSIM_FUZZ=ON (scripts/fuzz.sh) the targets are built as fuzzers.
set(LGSIM_FUZZ_TARGETS scenario_file aircraft_file gains_file set_override)
if(LGSIM_FUZZ)
  # The loaders and what they call, without Simbody: laws, aircraft data, runway, the controllers' parameters.
  set(src ${PROJECT_SOURCE_DIR})
  add_library(lgsim_inputs STATIC
    ${src}/gear_dynamics/param_check.cpp ${src}/gear_dynamics/pacejka.cpp ${src}/gear_dynamics/brake_actuator.cpp
    ${src}/gear_dynamics/oleo_strut.cpp ${src}/gear_dynamics/tire_radial.cpp ${src}/gear_dynamics/wheel_brake.cpp
    ${src}/gear_dynamics/tire_lateral.cpp ${src}/gear_dynamics/pilot_steering.cpp
    ${src}/models/aircraft.cpp ${src}/models/ground_loads.cpp ${src}/models/runway.cpp ${src}/models/model_names.cpp
    ${src}/controller/adrc.cpp ${src}/controller/adrc_laws.cpp ${src}/controller/adrc_torque.cpp ${src}/controller/anti_skid.cpp
    ${src}/controller/basic_controllers.cpp ${src}/controller/brake_system.cpp ${src}/controller/linear_adrc.cpp
    ${src}/controller/channel_combiner.cpp ${src}/controller/channelled_brake_system.cpp
    ${src}/controller/pbm.cpp ${src}/controller/pid.cpp ${src}/controller/sensors.cpp ${src}/controller/valve_model.cpp
    ${src}/scenarios/io/strict_yaml.cpp ${src}/scenarios/io/aircraft_file.cpp ${src}/scenarios/io/adrc_gains_file.cpp
    ${src}/scenarios/io/controller_section.cpp ${src}/scenarios/io/scenario_file.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/no_model_start_check.cpp)
  target_include_directories(lgsim_inputs PUBLIC ${src})
  target_compile_definitions(lgsim_inputs PUBLIC LGSIM_SOURCE_DIR="${src}")
  target_link_libraries(lgsim_inputs PUBLIC yaml-cpp Eigen3::Eigen Boost::headers)
endif()
foreach(t ${LGSIM_FUZZ_TARGETS})
  if(LGSIM_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE lgsim_inputs)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(replay_${t} fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(replay_${t} PRIVATE lgsim_scenarios)
    add_test(NAME fuzz_corpus_${t} COMMAND replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  endif()
endforeach()
