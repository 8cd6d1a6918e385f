# Finds cmgp's dependencies (all Debian 12 packages; nothing is vendored). Used both by the
# build and, through cmgpConfig.cmake, by projects consuming an installed cmgp.
include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(fcl 0.7)
find_dependency(yaml-cpp)
find_dependency(nlohmann_json 3)
find_dependency(Boost 1.74)

# Debian's OMPL 1.5 config defines variables only; give it the imported target OMPL 1.7+ ships.
# The package name must be lower-case: find_package(OMPL) does not find omplConfig.cmake.
find_dependency(ompl 1.5)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
