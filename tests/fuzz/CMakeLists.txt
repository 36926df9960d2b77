# libFuzzer targets (clang only): configure with CXX=clang++ -DDQSD_BUILD_FUZZERS=ON.
foreach(target fuzz_scenario fuzz_ship_file fuzz_geojson fuzz_ais fuzz_route fuzz_situation)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dqsd_io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
