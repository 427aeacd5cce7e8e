# Planners (ERRT and the baselines) are part of the errt library.
target_sources(errt PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ERRT.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/MultiGoalRegion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/TrajectoryImprover.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ExplorationEvaluator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ExplorationParameters.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ExplorationProblem.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/NBVPlanner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/FrontierSelector.cpp
)

# The planner presets (`errt plan --config greedy|conservative`; embedded in the CLI as well).
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/config/greedy.yaml ${CMAKE_CURRENT_SOURCE_DIR}/config/conservative.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/errt/config)
