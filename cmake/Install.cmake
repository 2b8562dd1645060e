# Installs the CMake package that lets a plugin be built out of tree:
#   find_package(CharToon) + target_link_libraries(p PRIVATE CharToon::sdk)
include(CMakePackageConfigHelpers)
set(CHARTOON_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CharToon)
install(EXPORT CharToonTargets NAMESPACE CharToon:: DESTINATION ${CHARTOON_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/CharToonConfig.cmake.in
  ${CMAKE_BINARY_DIR}/CharToonConfig.cmake INSTALL_DESTINATION ${CHARTOON_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/CharToonConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/CharToonConfig.cmake ${CMAKE_BINARY_DIR}/CharToonConfigVersion.cmake
  DESTINATION ${CHARTOON_CMAKE_DIR})

# The repertoire (features, faces) for the part library of an installed CharToon.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/repertoire/ DESTINATION ${CMAKE_INSTALL_DATADIR}/chartoon/repertoire
  PATTERN "*.sh" EXCLUDE)

# The web player for `chartoon export-web` of an installed CharToon (share/chartoon/web), when
# the browser build is there (scripts/build-web.sh; docs/web.md).
install(DIRECTORY ${CHARTOON_WEB_DIST_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/chartoon/web OPTIONAL)
