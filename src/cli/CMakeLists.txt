# The errt command-line tool: one executable, one source file per subcommand.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)

add_executable(errt_cli
  main.cpp
  CliError.cpp
  WorldCommand.cpp
  NmpcCommand.cpp
  NmpcConfig.cpp
  PlanCommand.cpp
)
set_target_properties(errt_cli PROPERTIES OUTPUT_NAME errt)
target_link_libraries(errt_cli PRIVATE errt::errt nlohmann_json::nlohmann_json CLI11::CLI11 yaml-cpp errt_build_options)
# `errt plan` reads maps through the library's validated OctoMap reader (src/world/OcTreeFile.h).
target_include_directories(errt_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
install(TARGETS errt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
