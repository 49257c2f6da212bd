add_executable(lgsim main.cpp tune.cpp compare.cpp)
target_link_libraries(lgsim PRIVATE lgsim_core CLI11::CLI11)
target_include_directories(lgsim PRIVATE ${PROJECT_SOURCE_DIR})
# The executable lives at build/lgsim (README contract).
set_target_properties(lgsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
