# The installed package (issue 24 item 5): `cmake --install build --prefix P` puts the library,
# its headers and the command line under P, and an outside project uses them with
#   find_package(twofacets CONFIG REQUIRED)   # CMAKE_PREFIX_PATH=P
#   target_link_libraries(my_agent PRIVATE twofacets::core)
# as examples/agents/cpp/ does (tests/agent/installed_package_test.sh builds it). Included after
# src/ and cmake/sanitizers.cmake, which complete twofacets_core's link interface.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TWOFACETS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/twofacets)
# Headers keep the source tree's layout: #include "agent/endpoint.hpp", "core/rng.hpp".
target_include_directories(twofacets_core PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/twofacets>)
set_target_properties(twofacets_core PROPERTIES EXPORT_NAME core)
set_target_properties(twofacets_pcg PROPERTIES EXPORT_NAME pcg)
set_target_properties(twofacets_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(twofacets_sanitizers PROPERTIES EXPORT_NAME sanitizers)

# The INTERFACE helpers are on the library's link interface (pcg-cpp's headers; the warnings
# and sanitizer flags only as link-only entries), so they travel with it.
install(TARGETS twofacets_core twofacets_pcg twofacets_warnings twofacets_sanitizers
        EXPORT twofacetsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS twofacets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twofacets
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${TWOFACETS_VERSION_HEADER} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twofacets/twofacets)
install(EXPORT twofacetsTargets NAMESPACE twofacets:: DESTINATION ${TWOFACETS_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/twofacetsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/twofacetsConfig.cmake INSTALL_DESTINATION ${TWOFACETS_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/twofacetsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/twofacetsConfig.cmake ${PROJECT_BINARY_DIR}/twofacetsConfigVersion.cmake
        DESTINATION ${TWOFACETS_INSTALL_CMAKEDIR})
