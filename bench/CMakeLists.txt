find_package(benchmark REQUIRED)

function(lgsim_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lgsim_scenarios benchmark::benchmark)
endfunction()

lgsim_bench(bench_reduced_model)
lgsim_bench(bench_multibody)

# Not a Google Benchmark: replays the thread pool's schedule over measured task costs (bench/SCALING.md).
add_executable(scaling_model scaling_model.cpp)
target_link_libraries(scaling_model PRIVATE lgsim_scenarios)
