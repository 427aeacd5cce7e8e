# The errt library: map layer, worlds, sensor and exploration, NMPC, objectives; the planners
# in ../planners add their sources to the same target.
add_library(errt)
add_library(errt::errt ALIAS errt)

target_sources(errt PRIVATE
  # map
  map/PlanningMap.cpp
  map/OctoMapValidityChecker.cpp
  map/VoxelMotionValidator.cpp
  map/StatePosition.cpp
  # world
  world/CaveGenerator.cpp
  world/CaveOptions.cpp
  world/MeshImporter.cpp
  world/OcTreeFile.cpp
  common/FileReplacement.cpp
  world/VoxelCounts.cpp
  world/VoxelGrid.cpp
  world/World.cpp
  # sensor
  sensor/SensorModel.cpp
  sensor/LidarModel.cpp
  sensor/SensorVisibility.cpp
  # exploration
  exploration/GoalGenerator.cpp
  exploration/InformationGain.cpp
  # nmpc
  nmpc/DynamicsModel.cpp
  nmpc/UavModel.cpp
  nmpc/NmpcOptions.cpp
  nmpc/NmpcSummary.cpp
  nmpc/NmpcProblem.cpp
  nmpc/MultipleShootingProblem.cpp
  nmpc/SingleShootingProblem.cpp
  nmpc/NmpcTnlp.cpp
  nmpc/NmpcSolver.cpp
  nmpc/FrontalLdlt.cpp
  nmpc/IpoptLinearSolver.cpp
  # objectives
  objectives/ActuationObjective.cpp
  objectives/InformationGainObjective.cpp
  objectives/ExplorationObjective.cpp
  # mission
  mission/WorldIndex.cpp
  mission/DiscoverableSpace.cpp
  mission/DiscoverySimulator.cpp
  mission/PathFollower.cpp
  mission/VehicleSimulator.cpp
  mission/MissionOptions.cpp
  mission/MissionSummary.cpp
  mission/ExplorationMission.cpp
)

target_include_directories(errt PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/planners/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Internal headers shared by the modules (common/): never installed.
target_include_directories(errt PRIVATE ${PROJECT_SOURCE_DIR}/src)
# assimp reads mesh worlds (world/MeshImporter.cpp) and is private: no public header includes it. Consumers of
# the shared library need nothing of it; a static library's link interface names assimp::assimp (and Ipopt), so
# then the installed package finds them too (errtPrivateDependencies.cmake, included by errtDependencies.cmake).
find_package(assimp 5 CONFIG REQUIRED)
# Ipopt (the NMPC solver, nmpc/) is private in the same way.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERRT_IPOPT REQUIRED QUIET IMPORTED_TARGET GLOBAL ipopt)
target_link_libraries(errt
  PUBLIC errt::ompl errt::octomap Eigen3::Eigen Boost::boost
  PRIVATE PkgConfig::ERRT_IPOPT assimp::assimp $<BUILD_INTERFACE:errt_build_options>)
if(NOT BUILD_SHARED_LIBS)
  # Without Ipopt the package is not found (errt_FOUND false, with the reason), rather than a fatal error.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/errtPrivateDependencies.cmake "find_dependency(assimp 5 CONFIG)\n"
    "find_dependency(PkgConfig)\npkg_check_modules(ERRT_IPOPT QUIET IMPORTED_TARGET GLOBAL ipopt)\n"
    "if(NOT ERRT_IPOPT_FOUND)\n  set(errt_FOUND FALSE)\n"
    "  set(errt_NOT_FOUND_MESSAGE \"the static errt needs Ipopt: pkg-config finds no ipopt (coinor-libipopt-dev)\")\n"
    "  return()\nendif()\n")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/errtPrivateDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/errt)
endif()
set_target_properties(errt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME errt)
target_compile_features(errt PUBLIC cxx_std_17)

# Installation and the CMake package.
include(CMakePackageConfigHelpers)
set(ERRT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/errt)
install(TARGETS errt EXPORT errtTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/errt ${PROJECT_SOURCE_DIR}/planners/include/errt
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT errtTargets NAMESPACE errt:: DESTINATION ${ERRT_CMAKE_DIR})
configure_package_config_file(errtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/errtConfig.cmake
  INSTALL_DESTINATION ${ERRT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/errtConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/errtConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/errtConfigVersion.cmake
  errtDependencies.cmake
  DESTINATION ${ERRT_CMAKE_DIR})
