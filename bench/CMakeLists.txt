find_package(benchmark REQUIRED)

function(lgsim_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lgsim_scenarios benchmark::benchmark)
endfunction()

lgsim_bench(bench_reduced_model)
lgsim_bench(bench_multibody)
