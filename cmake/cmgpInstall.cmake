# Installs headers, libraries, the cmgp executable and a relocatable CMake package:
# find_package(cmgp) gives cmgp::core and cmgp::ompl with their dependencies found transitively.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/cmgp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS cmgp_core cmgp_ompl cmgp_warnings EXPORT cmgpTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(TARGETS cmgp RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(EXPORT cmgpTargets NAMESPACE cmgp:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/cmgp")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/cmgpConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmgpConfig.cmake" INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/cmgp")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmgpConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/cmgpConfig.cmake" "${PROJECT_BINARY_DIR}/cmgpConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/cmgpDependencies.cmake" DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/cmgp")
