add_executable(lgsim main.cpp compare.cpp)
target_link_libraries(lgsim PRIVATE lgsim_core CLI11::CLI11)
# The executable lives at build/lgsim (README contract).
set_target_properties(lgsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
