function(dqsd_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dqsd_core benchmark::benchmark_main dqsd_warnings)
endfunction()

dqsd_benchmark(domain_benchmark domain/qsd_benchmark.cpp)
dqsd_benchmark(core_benchmark core/dqsd_benchmark.cpp)
dqsd_benchmark(motion_benchmark motion/propagate_benchmark.cpp)
