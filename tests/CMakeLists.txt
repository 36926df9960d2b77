include(GoogleTest)
function(dqsd_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dqsd_io GTest::gtest_main dqsd_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(${name} PRIVATE DQSD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             DQSD_BINARY="$<TARGET_FILE:dqsd>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dqsd_test(domain_tests domain/qsd_test.cpp domain/classic_domains_test.cpp domain/wang_qsd_test.cpp)
dqsd_test(ship_tests ship/nomoto_test.cpp ship/steering_gear_test.cpp ship/derivatives_test.cpp ship/propulsion_test.cpp)
dqsd_test(motion_tests motion/turning_test.cpp motion/zigzag_test.cpp motion/mmg_model_test.cpp motion/surge_test.cpp
          motion/track_keeping_test.cpp motion/lane_pair_test.cpp)
dqsd_test(core_tests core/human_submodel_test.cpp core/circumstance_submodel_test.cpp
          core/ship_submodel_test.cpp core/dqsd_test.cpp)
dqsd_test(io_tests io/ship_file_test.cpp io/scenario_file_test.cpp io/route_picture_test.cpp io/picture_frame_test.cpp
          io/figures_test.cpp io/ais_test.cpp io/route_rtz_test.cpp io/route_s421_test.cpp io/chart_test.cpp io/route_replay_test.cpp
          io/nmea_test.cpp io/nmea_transport_test.cpp io/ais_encoder_test.cpp io/traffic_situation_test.cpp)
target_link_libraries(io_tests PRIVATE PkgConfig::CAIRO PkgConfig::LIBXML2 nlohmann_json::nlohmann_json)
add_dependencies(io_tests dqsd)  # the chart test runs `dqsd inspect`
target_compile_definitions(io_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(cli_tests cli/cli_test.cpp cli/bad_input_test.cpp cli/ais_cli_test.cpp cli/simulate_cli_test.cpp
          cli/route_check_cli_test.cpp cli/helm_cli_test.cpp cli/situation_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json dqsd_world)
add_dependencies(cli_tests dqsd)
target_compile_definitions(cli_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(world_tests world/geo_test.cpp world/polygon_ops_test.cpp world/collision_world_test.cpp
          world/world_test.cpp world/target_domain_test.cpp)
target_compile_definitions(world_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(colregs_tests colregs/colregs_test.cpp colregs/decision_points_test.cpp colregs/corpus_test.cpp
           colregs/route_check_test.cpp colregs/routeing_rules_test.cpp colregs/traffic_separation_test.cpp)
target_link_libraries(colregs_tests PRIVATE yaml-cpp)
dqsd_test(plan_tests plan/planner_test.cpp plan/trajectory_test.cpp plan/dubins_test.cpp plan/guide_test.cpp
          plan/route_quality_test.cpp plan/closed_loop_test.cpp plan/contract_test.cpp)
target_include_directories(plan_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/plan)
# The contract test of the OMPL state conversion includes src/plan/ompl_problem.hpp.
find_package(ompl REQUIRED)
target_include_directories(plan_tests SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_definitions(plan_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
set_tests_properties(${plan_tests_TESTS} PROPERTIES TIMEOUT 600)
# The examples' entry point (docs/library.md), built and run like a test.
add_executable(autopilot_example examples/autopilot.cpp)
target_link_libraries(autopilot_example PRIVATE dqsd_smooth dqsd_warnings)
add_test(NAME autopilot_example COMMAND autopilot_example)
dqsd_test(smooth_tests smooth/nlp_evaluator_test.cpp smooth/smoother_test.cpp
          smooth/leg_optimiser_test.cpp)
target_link_libraries(smooth_tests PRIVATE dqsd_smooth)
target_include_directories(smooth_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/smooth ${CMAKE_CURRENT_SOURCE_DIR}/smooth ${CMAKE_CURRENT_SOURCE_DIR}/plan)
target_compile_definitions(smooth_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
set_tests_properties(${smooth_tests_TESTS} PROPERTIES TIMEOUT 900)
dqsd_test(helm_tests helm/helm_test.cpp)
target_link_libraries(helm_tests PRIVATE dqsd_helm)
target_compile_definitions(helm_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
dqsd_test(sim_tests sim/simulate_test.cpp)
target_link_libraries(sim_tests PRIVATE dqsd_sim)
target_compile_definitions(sim_tests PRIVATE DQSD_MAPS="${PROJECT_SOURCE_DIR}/maps")
set_tests_properties(${sim_tests_TESTS} PROPERTIES TIMEOUT 600)
dqsd_test(bench_tests bench/bench_test.cpp)
target_link_libraries(bench_tests PRIVATE dqsd_bench)
add_dependencies(bench_tests dqsd)
set_tests_properties(${bench_tests_TESTS} PROPERTIES TIMEOUT 1200)
if(DQSD_BUILD_PYTHON)
  # The Python module's suite (pytest), against the module just built and the shipped maps.
  add_test(NAME python_bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DQSD_MAPS=${PROJECT_SOURCE_DIR}/maps"
    TIMEOUT 600)
  # benchmarks/distributed/dask_bench.py on a local Dask cluster of 2 workers against `dqsd bench`
  # (tests/distributed; Debian's python3-distributed, which setup.sh installs for the tests).
  add_test(NAME dask_bench
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/distributed)
  set_tests_properties(dask_bench PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DQSD_MAPS=${PROJECT_SOURCE_DIR}/maps;DQSD_BINARY=$<TARGET_FILE:dqsd>;DQSD_DASK_BENCH=${PROJECT_SOURCE_DIR}/benchmarks/distributed/dask_bench.py"
    TIMEOUT 300)
endif()
# The replay page (route.html) in headless Chromium (Debian's chromium; setup.sh installs it):
# pytest drives `dqsd plan`, `dqsd simulate` and Chromium (tests/replay). Not under the
# sanitizers: the page is the same, and io_tests checks its C++ there (RouteReplay.*).
if(NOT DQSD_SANITIZE)
  if(NOT Python3_EXECUTABLE)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
  endif()
  find_program(DQSD_CHROMIUM NAMES chromium chromium-browser)
  add_test(NAME route_replay_chromium
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/replay)
  set_tests_properties(route_replay_chromium PROPERTIES
    ENVIRONMENT "DQSD_BINARY=$<TARGET_FILE:dqsd>;DQSD_MAPS=${PROJECT_SOURCE_DIR}/maps;DQSD_CHROMIUM=${DQSD_CHROMIUM}"
    TIMEOUT 300)
endif()
