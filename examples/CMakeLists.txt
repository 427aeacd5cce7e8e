# Example programs: each one shows one way to use errt.
function(errt_add_example name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE errt::errt errt_build_options)
endfunction()

errt_add_example(example_validity_checker validity_checker.cpp)
errt_add_example(example_nmpc_solve nmpc_solve.cpp)
errt_add_example(example_multi_goal_planner multi_goal_planner.cpp)
errt_add_example(example_exploration_plan exploration_plan.cpp)
errt_add_example(example_exploration_mission exploration_mission.cpp)
