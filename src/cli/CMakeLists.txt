# The errt command-line tool: one executable, one source file per subcommand.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)

add_executable(errt_cli
  main.cpp
  CliError.cpp
  DataDirectories.cpp
  WorldCommand.cpp
  NmpcCommand.cpp
  NmpcConfig.cpp
  PlanCommand.cpp
  PlannerConfig.cpp
  PlannerOptions.cpp
  YamlFields.cpp
  ClosestName.cpp
  TextFile.cpp
  WorldSource.cpp
  MissionConfig.cpp
  MissionOutputs.cpp
  ExploreCommand.cpp
  StopSignal.cpp
  OutputFiles.cpp
  BenchPlanning.cpp
  BenchCommand.cpp
  BenchExploration.cpp
)
set_target_properties(errt_cli PROPERTIES OUTPUT_NAME errt)
target_link_libraries(errt_cli PRIVATE errt::errt nlohmann_json::nlohmann_json CLI11::CLI11 yaml-cpp errt_build_options)
# `errt plan` reads maps through the library's validated OctoMap reader (src/world/OcTreeFile.h).
target_include_directories(errt_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
install(TARGETS errt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The planner presets (planners/config/*.yaml) embedded into a generated header, so that
# `--config greedy|conservative` works from any directory; the files are also installed (planners/CMakeLists.txt).
set(ERRT_PRESET_DIR ${PROJECT_SOURCE_DIR}/planners/config)
file(READ ${ERRT_PRESET_DIR}/greedy.yaml ERRT_PRESET_GREEDY)
file(READ ${ERRT_PRESET_DIR}/conservative.yaml ERRT_PRESET_CONSERVATIVE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${ERRT_PRESET_DIR}/greedy.yaml ${ERRT_PRESET_DIR}/conservative.yaml)
configure_file(PlannerPresets.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/PlannerPresets.h @ONLY)
target_include_directories(errt_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The mission pictures are drawn by plot_mission.py, the benchmark's by plot_bench.py (Debian's python3 +
# matplotlib): found next to the sources in the build tree, or in share/errt/scripts once installed.
install(PROGRAMS plot_mission.py plot_bench.py DESTINATION ${CMAKE_INSTALL_DATADIR}/errt/scripts)
# The installed tool also looks next to itself (<bin>/../share/errt), so an install under another prefix than the
# configured one finds its files (src/cli/DataDirectories.h).
target_compile_definitions(errt_cli PRIVATE ERRT_SCRIPT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ERRT_RELATIVE_DATA_DIR="${CMAKE_INSTALL_DATADIR}/errt" ERRT_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/errt"
  ERRT_VERSION="${PROJECT_VERSION}")

# `errt bench planning` reads the exploration snapshots (benchmarks/data: index snapshots.yaml and the .bt maps) from
# the source tree, or from share/errt/snapshots once installed.
install(FILES ${PROJECT_SOURCE_DIR}/benchmarks/data/snapshots.yaml ${PROJECT_SOURCE_DIR}/benchmarks/data/cave1_known10.bt
  ${PROJECT_SOURCE_DIR}/benchmarks/data/cave1_known30.bt ${PROJECT_SOURCE_DIR}/benchmarks/data/cave1_known60.bt
  DESTINATION ${CMAKE_INSTALL_DATADIR}/errt/snapshots)
target_compile_definitions(errt_cli PRIVATE ERRT_SNAPSHOT_DIR="${PROJECT_SOURCE_DIR}/benchmarks/data")
