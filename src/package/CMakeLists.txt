# The installable package (issue #17): `cmake --install build --prefix P` puts the headers, the
# layer libraries and `dqsd` under P, with a CMake package (find_package(dqsd) gives dqsd::dqsd
# and the per-layer targets dqsd::domain ... dqsd::bench) and a pkg-config file.
include(CMakePackageConfigHelpers)

# The umbrella target: every layer.
get_property(layers GLOBAL PROPERTY DQSD_LAYERS)
add_library(dqsd_all INTERFACE)
target_link_libraries(dqsd_all INTERFACE ${layers})
set_target_properties(dqsd_all PROPERTIES EXPORT_NAME dqsd)
add_library(dqsd::dqsd ALIAS dqsd_all)

# The layers are static: their private dependencies are part of their link interface, so the
# warnings target (compile options only, nothing to link) is exported with them.
install(TARGETS ${layers} dqsd_all dqsd_warnings EXPORT dqsdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS dqsd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/dqsd DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT dqsdTargets NAMESPACE dqsd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqsd)
configure_package_config_file(dqsdConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dqsdConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqsd)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dqsdConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dqsdConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/dqsdConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqsd)
configure_file(dqsd.pc.in ${CMAKE_CURRENT_BINARY_DIR}/dqsd.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dqsd.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
