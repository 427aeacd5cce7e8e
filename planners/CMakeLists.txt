# Planners (ERRT and the baselines) are part of the errt library.
target_sources(errt PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ERRT.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/MultiGoalRegion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/TrajectoryImprover.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ExplorationEvaluator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ExplorationProblem.cpp
)
