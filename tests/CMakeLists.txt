include(GoogleTest)
function(dqsd_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dqsd_io GTest::gtest_main dqsd_warnings)
  target_compile_definitions(${name} PRIVATE DQSD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             DQSD_BINARY="$<TARGET_FILE:dqsd>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dqsd_test(domain_tests domain/qsd_test.cpp domain/classic_domains_test.cpp domain/wang_qsd_test.cpp)
dqsd_test(ship_tests ship/nomoto_test.cpp ship/steering_gear_test.cpp ship/derivatives_test.cpp)
dqsd_test(motion_tests motion/turning_test.cpp motion/zigzag_test.cpp motion/mmg_model_test.cpp
          motion/track_keeping_test.cpp)
dqsd_test(core_tests core/human_submodel_test.cpp core/circumstance_submodel_test.cpp
          core/ship_submodel_test.cpp core/dqsd_test.cpp)
dqsd_test(io_tests io/ship_file_test.cpp io/scenario_file_test.cpp io/route_picture_test.cpp
          io/figures_test.cpp)
target_link_libraries(io_tests PRIVATE PkgConfig::CAIRO)
target_compile_definitions(io_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(cli_tests cli/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_tests dqsd)
target_compile_definitions(cli_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(world_tests world/geo_test.cpp world/polygon_ops_test.cpp world/collision_world_test.cpp
          world/world_test.cpp)
target_compile_definitions(world_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(plan_tests plan/planner_test.cpp plan/trajectory_test.cpp)
target_compile_definitions(plan_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
set_tests_properties(${plan_tests_TESTS} PROPERTIES TIMEOUT 600)
add_executable(autopilot_example plan/autopilot_example.cpp)
target_link_libraries(autopilot_example PRIVATE dqsd_plan dqsd_warnings)
add_test(NAME autopilot_example COMMAND autopilot_example)
