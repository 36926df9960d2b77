include(GoogleTest)
function(dqsd_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dqsd_io dqsd_core GTest::gtest_main dqsd_warnings)
  target_compile_definitions(${name} PRIVATE DQSD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             DQSD_BINARY="$<TARGET_FILE:dqsd>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dqsd_test(domain_tests domain/qsd_test.cpp domain/classic_domains_test.cpp domain/wang_qsd_test.cpp)
