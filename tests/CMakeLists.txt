# Unit tests: one GoogleTest executable per area, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# errt_add_test(<name> <sources...>): a test executable linked to errt and gtest_main.
function(errt_add_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(${name} PRIVATE errt::errt GTest::gtest GTest::gtest_main errt_build_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

errt_add_test(test_map
  unit/map/PlanningMapTest.cpp
  unit/map/ValidityCheckerTest.cpp
  unit/map/MotionValidatorTest.cpp
)
# world
errt_add_test(test_world
  unit/world/CaveGeneratorTest.cpp
  unit/world/WorldIoTest.cpp
  unit/world/WorldTest.cpp
  unit/world/MeshImporterTest.cpp
)
target_compile_definitions(test_world PRIVATE ERRT_TEST_MESH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/meshes")
# `errt world ...` end to end: each case runs the built errt executable (tests/cli/WorldCliTest.cmake).
foreach(case generate_info determinism help info_missing info_corrupt info_truncated bad_resolution
        unwritable_output import_room import_bad_input)
  add_test(NAME cli_world_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_world_${case}
            -DMESHES=${CMAKE_CURRENT_SOURCE_DIR}/data/meshes -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/WorldCliTest.cmake)
  set_tests_properties(cli_world_${case} PROPERTIES TIMEOUT 120 LABELS cli)
endforeach()
# sensor and exploration
errt_add_test(test_sensor
  unit/sensor/LidarModelTest.cpp
  unit/sensor/SensorVisibilityTest.cpp
)
errt_add_test(test_exploration
  unit/exploration/InformationGainTest.cpp
  unit/exploration/GoalGeneratorTest.cpp
  unit/exploration/InformationGainObjectiveTest.cpp
)
# nmpc
errt_add_test(test_nmpc
  unit/nmpc/UavModelTest.cpp
  unit/nmpc/NmpcOptionsTest.cpp
  unit/nmpc/NmpcProblemTest.cpp
  unit/nmpc/NmpcSolverTest.cpp
  unit/nmpc/ActuationObjectiveTest.cpp
  unit/nmpc/FrontalLdltTest.cpp
)
# The derivative tests reach the solver-independent NLP classes in src/nmpc.
target_include_directories(test_nmpc PRIVATE ${PROJECT_SOURCE_DIR}/src)
# `errt nmpc` on a small path: JSON on success, one error line naming the line on bad input (tests/cli/NmpcCliTest.cmake).
foreach(case json bad_csv)
  add_test(NAME cli_nmpc_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_nmpc_${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/NmpcCliTest.cmake)
  set_tests_properties(cli_nmpc_${case} PROPERTIES TIMEOUT 120 LABELS cli)
endforeach()
# planners
errt_add_test(test_planners
  unit/planners/MultiGoalRegionTest.cpp
  unit/planners/TrajectoryImproverTest.cpp
  unit/planners/GenericPlannerTest.cpp
  unit/planners/MultiGoalPlannerTest.cpp
  unit/planners/ERRTParametersTest.cpp
  unit/planners/SeededNearestNeighborsTest.cpp
  unit/planners/SeededRRTstarTest.cpp
)
errt_add_test(test_exploration_planner
  unit/planners/ExplorationPlannerTest.cpp
  unit/planners/ExplorationObjectiveTest.cpp
  unit/planners/EvaluatorTerminationTest.cpp
)
target_compile_definitions(test_exploration_planner PRIVATE ERRT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# baselines: the NBV-style planner and the frontier + RRT* policy
errt_add_test(test_baselines
  unit/planners/NBVPlannerTest.cpp
  unit/planners/FrontierSelectorTest.cpp
)
target_compile_definitions(test_baselines PRIVATE ERRT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# `errt plan` end to end on the shipped partial cave map (tests/cli/PlanCliTest.cmake).
foreach(case json rrtstar baselines missing_map start_outside start_unknown config_preset config_file config_unknown_key
             config_out_of_range config_wrong_type config_duplicate_key config_one_document
             map_dependent_errors)
  add_test(NAME cli_plan_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DMAP=${CMAKE_CURRENT_SOURCE_DIR}/data/cave1_known30.bt
            -DCASE=${case} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_plan_${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/PlanCliTest.cmake)
  set_tests_properties(cli_plan_${case} PROPERTIES TIMEOUT 120 LABELS cli)
endforeach()
# mission
errt_add_test(test_mission_sim
  unit/mission/DiscoveryTest.cpp
  unit/mission/VehicleTest.cpp
)
errt_add_test(test_mission
  unit/mission/ExplorationMissionTest.cpp
)
# `errt explore` end to end on tests/data/two_rooms.bt (tests/cli/ExploreCliTest.cmake).
foreach(case complete pictures missing_world corrupt_world start_in_obstacle start_outside bad_tuning
             mesh_no_triangles mesh_world unknown_mission_key
             bad_lateral_speed tuning_mission_keys mission_inputs stopped_by_signal)
  add_test(NAME cli_explore_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_explore_${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/ExploreCliTest.cmake)
  set_tests_properties(cli_explore_${case} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()
# `errt bench exploration` and `errt bench merge` on tests/data/two_rooms.bt (tests/cli/BenchCliTest.cmake).
foreach(case shards_merge outputs bad_shard unknown_planner bad_tuning stopped_by_signal late_signal)
  add_test(NAME cli_bench_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bench_${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/BenchCliTest.cmake)
  set_tests_properties(cli_bench_${case} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()

# The tuning file `errt explore` writes (tests/unit/cli), on the command-line tool's configuration sources, and the
# internal order statistics (tests/unit/common).
set(ERRT_CLI_DIR ${PROJECT_SOURCE_DIR}/src/cli)
errt_add_test(test_cli_config unit/cli/TuningFileTest.cpp unit/cli/StopSignalTest.cpp unit/common/OrderStatisticsTest.cpp
  ${ERRT_CLI_DIR}/PlannerConfig.cpp ${ERRT_CLI_DIR}/YamlFields.cpp ${ERRT_CLI_DIR}/TextFile.cpp
  ${ERRT_CLI_DIR}/ClosestName.cpp ${ERRT_CLI_DIR}/MissionConfig.cpp ${ERRT_CLI_DIR}/CliError.cpp
  ${ERRT_CLI_DIR}/StopSignal.cpp ${ERRT_CLI_DIR}/OutputFiles.cpp)
target_include_directories(test_cli_config PRIVATE ${ERRT_CLI_DIR} ${PROJECT_SOURCE_DIR}/src
  ${PROJECT_BINARY_DIR}/src/cli/generated)
target_link_libraries(test_cli_config PRIVATE yaml-cpp)

# bench
# The exploration snapshots of `errt bench planning` (benchmarks/data), regenerated and compared, and
# ExplorationProblem::buildSetup(), the problem every benchmarked planner runs on.
errt_add_test(test_bench
  unit/bench/SnapshotDataTest.cpp
  unit/bench/BuildSetupTest.cpp
)
target_link_libraries(test_bench PRIVATE yaml-cpp)
target_compile_definitions(test_bench PRIVATE ERRT_SNAPSHOT_DIR="${PROJECT_SOURCE_DIR}/benchmarks/data"
  ERRT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# `errt bench planning` end to end: a tiny OMPL Benchmark, its .log parsed (tests/cli/BenchPlanningCliTest.cmake).
foreach(case log snapshots deterministic bad_input)
  add_test(NAME cli_bench_planning_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DCASE=${case}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bench_planning_${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/BenchPlanningCliTest.cmake)
  set_tests_properties(cli_bench_planning_${case} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()

# robustness
# Bad input to the library's entry points (docs/robustness.md, "Inputs").
errt_add_test(test_robustness unit/robustness/RobustnessTest.cpp)
# Every command on bad input: a non-zero exit and one line, never a crash; `errt plan` twice gives the same plan
# (tests/cli/RobustnessCliTest.cmake).
foreach(case plan_nonfinite_start plan_bad_bounds plan_bad_counts plan_unknown_planner plan_bad_map_file
             plan_start_in_obstacle plan_fully_known plan_determinism explore_nonfinite_start explore_bad_resolution
             explore_bad_time_limit explore_unknown_planner explore_bad_world_file nmpc_bad_path nmpc_bad_state
             nmpc_bad_config world_bad_input bench_bad_input bad_integers output_failures)
  add_test(NAME cli_robustness_${case}
    COMMAND ${CMAKE_COMMAND} -DERRT=$<TARGET_FILE:errt_cli> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_robustness_${case} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RobustnessCliTest.cmake)
  set_tests_properties(cli_robustness_${case} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()

# The public headers: errt/errt.h includes each of them (tests/cli/UmbrellaHeaderTest.cmake). The
# installed-package consumer (tests/consumer) is built and run by dev.sh after `cmake --install`, not by ctest.
add_test(NAME umbrella_header COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/UmbrellaHeaderTest.cmake)

# Every public declaration is documented and the docs' links resolve: Doxygen warns of nothing
# (tests/docs/DoxygenWarningsTest.cmake). Doxygen is one of the project's packages (dev.sh); without it the test is
# left out.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_test(NAME docs_doxygen_no_warnings COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
    -DDOXYFILE=${PROJECT_BINARY_DIR}/docs/Doxyfile.docs -DOUT=${CMAKE_CURRENT_BINARY_DIR}/docs_doxygen
    -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/DoxygenWarningsTest.cmake)
  set_tests_properties(docs_doxygen_no_warnings PROPERTIES LABELS docs)
endif()
