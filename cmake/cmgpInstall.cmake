# Installs headers, libraries, the cmgp executable, the reference problems and a relocatable CMake
# package: find_package(cmgp) gives cmgp::core and cmgp::ompl with their dependencies found
# transitively (cmgpDependencies.cmake, installed next to the config).
#
#   cmake --install build --prefix /opt/cmgp
#   <prefix>/include/cmgp/...                      public headers (one include root)
#   <prefix>/lib/libcmgp_core.a, libcmgp_ompl.a
#   <prefix>/bin/cmgp
#   <prefix>/bin/cmgp-bench-report                 benchmarks/report (Table I from a bench database)
#   <prefix>/share/cmgp/problems/*.yaml            the seven reference problems
#   <prefix>/lib/cmake/cmgp/cmgpConfig.cmake, cmgpConfigVersion.cmake, cmgpTargets*.cmake,
#                           cmgpDependencies.cmake
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMGP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/cmgp")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/cmgp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
# cmgp_warnings is linked PRIVATE; a static library still names it in its exported link interface
# as $<LINK_ONLY:...>, so it is part of the export set. That passes on its link options only (the
# sanitizer runtime of a CMGP_SANITIZE build), never its warning flags.
install(TARGETS cmgp_core cmgp_ompl cmgp_warnings EXPORT cmgpTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(TARGETS cmgp RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(PROGRAMS "${PROJECT_SOURCE_DIR}/benchmarks/report" DESTINATION "${CMAKE_INSTALL_BINDIR}"
  RENAME cmgp-bench-report)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/examples/problems" DESTINATION "${CMAKE_INSTALL_DATADIR}/cmgp"
  FILES_MATCHING PATTERN "*.yaml")
install(EXPORT cmgpTargets NAMESPACE cmgp:: DESTINATION "${CMGP_INSTALL_CMAKEDIR}")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/cmgpConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmgpConfig.cmake" INSTALL_DESTINATION "${CMGP_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmgpConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/cmgpConfig.cmake" "${PROJECT_BINARY_DIR}/cmgpConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/cmgpDependencies.cmake" DESTINATION "${CMGP_INSTALL_CMAKEDIR}")
