add_executable(dqsd main.cpp domain_command.cpp inspect_command.cpp plan_command.cpp figures_command.cpp maneuver_command.cpp track_command.cpp bench_command.cpp colregs_command.cpp ais_command.cpp simulate_command.cpp helm_command.cpp)
target_compile_definitions(dqsd PRIVATE DQSD_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/maps/strait-crossing.yaml"
                                       DQSD_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
set_target_properties(dqsd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(dqsd PRIVATE dqsd_bench dqsd_helm dqsd_sim dqsd_io dqsd_smooth dqsd_core dqsd_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
