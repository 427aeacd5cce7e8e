# Finds the libraries errt is built on. Used by the build and, installed, by errtConfig.cmake,
# so that consumers only write find_package(errt CONFIG REQUIRED) and link errt::errt.
include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 CONFIG)
find_dependency(Boost 1.71 COMPONENTS serialization filesystem system)
find_dependency(octomap CONFIG)
find_dependency(ompl 1.5 CONFIG)
# Ipopt and assimp are private (no public header includes them): the build finds them (src/CMakeLists.txt), and
# a shared errt's consumers need neither. A static errt's link interface names them, so its consumers find them
# here (errtPrivateDependencies.cmake, written only for a static build).
include("${CMAKE_CURRENT_LIST_DIR}/errtPrivateDependencies.cmake" OPTIONAL)

# OMPL 1.5 exports variables only: wrap them in an imported target.
if(NOT TARGET errt::ompl)
  add_library(errt::ompl INTERFACE IMPORTED GLOBAL)
  set_target_properties(errt::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
# OctoMap 1.9 exports targets without include directories: wrap them too.
if(NOT TARGET errt::octomap)
  add_library(errt::octomap INTERFACE IMPORTED GLOBAL)
  set_target_properties(errt::octomap PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OCTOMAP_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OCTOMAP_LIBRARIES}")
endif()
