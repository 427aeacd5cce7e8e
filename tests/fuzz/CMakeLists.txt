# libFuzzer targets (ERRT_BUILD_FUZZERS, clang only): the .bt/.ot reader, the YAML configuration, mesh import and
# ExplorationProblem::solve() on small random maps. The library is instrumented through errt_build_options
# (-fsanitize=fuzzer-no-link,address,undefined, top-level CMakeLists.txt); run them with tests/fuzz/run_fuzzers.sh.
find_package(yaml-cpp REQUIRED)

# errt_add_fuzzer(<name> <sources...>): a libFuzzer executable linked to errt.
function(errt_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE errt::errt errt_build_options)
endfunction()

# The internal OctoMap reader (src/world/OcTreeFile.h) is reached through the library's private headers.
errt_add_fuzzer(fuzz_octree_file FuzzOcTreeFile.cpp)
target_include_directories(fuzz_octree_file PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The CLI's configuration parsers, compiled into the fuzzer with the generated presets header (src/cli).
set(ERRT_CLI_DIR ${PROJECT_SOURCE_DIR}/src/cli)
errt_add_fuzzer(fuzz_planner_config FuzzPlannerConfig.cpp ${ERRT_CLI_DIR}/PlannerConfig.cpp
  ${ERRT_CLI_DIR}/YamlFields.cpp ${ERRT_CLI_DIR}/TextFile.cpp ${ERRT_CLI_DIR}/MissionConfig.cpp
  ${ERRT_CLI_DIR}/CliError.cpp ${ERRT_CLI_DIR}/ClosestName.cpp ${ERRT_CLI_DIR}/NmpcConfig.cpp)
target_include_directories(fuzz_planner_config PRIVATE ${ERRT_CLI_DIR} ${PROJECT_SOURCE_DIR}/src
                                                   ${PROJECT_BINARY_DIR}/src/cli/generated)
target_link_libraries(fuzz_planner_config PRIVATE yaml-cpp)

errt_add_fuzzer(fuzz_mesh_import FuzzMeshImport.cpp)
errt_add_fuzzer(fuzz_plan FuzzPlan.cpp)
