# One target per layer (docs/design.md §3); dependencies point downward only.
include(GNUInstallDirs)
function(dqsd_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(dqsd_${name} STATIC ${L_SOURCES})
  add_library(dqsd::${name} ALIAS dqsd_${name})
  target_include_directories(dqsd_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(dqsd_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY DQSD_LAYERS dqsd_${name})
  target_link_libraries(dqsd_${name} PUBLIC ${L_PUBLIC_DEPS} PRIVATE dqsd_warnings ${L_PRIVATE_DEPS})
endfunction()

dqsd_layer(domain
  SOURCES domain/qsd.cpp domain/qsd_polygon.cpp domain/polygon.cpp domain/classic_domains.cpp domain/wang_qsd.cpp
  PUBLIC_DEPS Eigen3::Eigen)
dqsd_layer(ship
  SOURCES ship/particulars.cpp ship/derivatives.cpp ship/nomoto.cpp ship/steering_gear.cpp ship/presets.cpp ship/propulsion.cpp
  PUBLIC_DEPS Eigen3::Eigen)
dqsd_layer(motion
  SOURCES motion/sway_yaw_model.cpp motion/propagate.cpp motion/turning.cpp motion/nomoto_model.cpp motion/zigzag.cpp motion/mmg_model.cpp motion/track_keeping.cpp
  PUBLIC_DEPS dqsd_ship)
dqsd_layer(core
  SOURCES core/ship_submodel.cpp core/human_submodel.cpp core/circumstance_submodel.cpp core/dqsd.cpp
          core/signals.cpp
  PUBLIC_DEPS dqsd_domain dqsd_ship dqsd_motion)
find_package(fcl REQUIRED)
find_package(GEOS 3.10 REQUIRED)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
dqsd_layer(world
  SOURCES world/geo.cpp world/map.cpp world/polygon_ops.cpp world/exact_geometry.cpp
          world/traffic.cpp world/conditions.cpp world/collision_world.cpp world/target_domain.cpp world/world.cpp world/scenario.cpp
          world/validation.cpp world/routeing.cpp world/routeing_index.cpp
  PUBLIC_DEPS dqsd_core
  PRIVATE_DEPS fcl GEOS::geos_c ${GEOGRAPHICLIB_LIBRARY})
dqsd_layer(colregs
  SOURCES colregs/options.cpp colregs/encounters.cpp colregs/decision_points.cpp colregs/rule_costs.cpp colregs/evaluation.cpp colregs/restricted_visibility.cpp colregs/route_check.cpp colregs/routeing_rules.cpp colregs/narrow_channel.cpp colregs/traffic_separation.cpp
  PUBLIC_DEPS dqsd_world)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
dqsd_layer(plan
  SOURCES plan/options.cpp plan/problem.cpp plan/trajectory.cpp plan/objective.cpp plan/closed_loop.cpp plan/verify.cpp plan/guide.cpp
          plan/route_quality.cpp plan/ompl_problem.cpp plan/ompl_search.cpp plan/route_repair.cpp
          plan/rule_manoeuvres.cpp plan/replan_memory.cpp plan/planner.cpp plan/brief_report.cpp plan/planner_registry.cpp plan/sail.cpp plan/baselines.cpp
          plan/dubins.cpp
  PUBLIC_DEPS dqsd_world dqsd_colregs
  PRIVATE_DEPS ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
target_include_directories(dqsd_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
dqsd_layer(smooth
  SOURCES smooth/options.cpp smooth/problem.cpp smooth/smoothing_problem.cpp smooth/nlp_evaluator.cpp smooth/ipopt_adapter.cpp smooth/smoother.cpp
          smooth/leg_nlp.cpp smooth/leg_optimiser.cpp smooth/final_route.cpp
  PUBLIC_DEPS dqsd_plan
  PRIVATE_DEPS PkgConfig::IPOPT)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET GLOBAL libxml-2.0)
find_package(GDAL 3.2 REQUIRED)
dqsd_layer(sim
  SOURCES sim/targets.cpp sim/metrics.cpp sim/simulate.cpp
  PUBLIC_DEPS dqsd_plan)
dqsd_layer(io
  SOURCES io/ship_file.cpp io/input_error.cpp io/geojson.cpp io/scenario_file.cpp io/target_behaviour.cpp io/route_writer.cpp io/route_reader.cpp
          io/route_picture.cpp io/picture_frame.cpp io/route_replay.cpp io/plot.cpp io/figures.cpp io/ais.cpp io/ais_traffic.cpp io/iso8601.cpp io/route_rtz.cpp io/route_plan.cpp io/route_s421.cpp io/chart.cpp
          io/nmea.cpp io/nmea_transport.cpp io/ais_encoder.cpp io/traffic_situation.cpp
  PUBLIC_DEPS dqsd_world dqsd_plan dqsd_smooth
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json PkgConfig::CAIRO PkgConfig::LIBXML2 GDAL::GDAL)
dqsd_layer(helm
  SOURCES helm/helm.cpp helm/nmea_ship.cpp
  PUBLIC_DEPS dqsd_io dqsd_plan dqsd_sim)
dqsd_layer(bench
  SOURCES bench/bench.cpp bench/report.cpp
  PUBLIC_DEPS dqsd_io dqsd_smooth
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_subdirectory(cli)
add_subdirectory(package)
