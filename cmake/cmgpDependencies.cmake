# Finds cmgp's dependencies (all Debian 12 packages; nothing is vendored). Used both by the
# build and, through cmgpConfig.cmake, by projects consuming an installed cmgp: cmgp::core is a
# static library whose private dependencies (fcl, yaml-cpp, nlohmann_json, Boost) are exported as
# $<LINK_ONLY:...>, so a consumer must find them too.
include(CMakeFindDependencyMacro)

# Inside find_package(cmgp) a missing dependency makes cmgp "not found" with a message naming it
# (find_dependency); in cmgp's own build every dependency is required.
macro(cmgp_find_dependency)
  if(CMAKE_FIND_PACKAGE_NAME STREQUAL "cmgp")
    find_dependency(${ARGV})
  else()
    find_package(${ARGV} REQUIRED)
  endif()
endmacro()

cmgp_find_dependency(Eigen3 3.3 NO_MODULE)
cmgp_find_dependency(fcl 0.7)
cmgp_find_dependency(yaml-cpp)
cmgp_find_dependency(nlohmann_json 3)
cmgp_find_dependency(Boost 1.74)

# Debian's OMPL 1.5 config defines variables only; give it the imported target OMPL 1.7+ ships.
# The package name must be lower-case: find_package(OMPL) does not find omplConfig.cmake.
cmgp_find_dependency(ompl 1.5)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
