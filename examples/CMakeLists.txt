# Example programs: each one shows one way to use errt. With the tests, each is also run by ctest: it must exit with
# 0 and print what it is about (the regex). They are built with the project; a program of your own finds the
# installed package instead: `find_package(errt CONFIG REQUIRED)` and `target_link_libraries(app PRIVATE errt::errt)`
# (README, tests/consumer).
function(errt_add_example name source expect)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE errt::errt errt_build_options)
  if(ERRT_BUILD_TESTS)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:${name}> "-DEXPECT=${expect}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/RunExample.cmake)
    set_tests_properties(${name} PROPERTIES TIMEOUT 180 LABELS example)
  endif()
endfunction()

errt_add_example(example_validity_checker validity_checker.cpp "start valid: 1")
errt_add_example(example_nmpc_solve nmpc_solve.cpp "straight: NMPC success.*90-degree turn: NMPC success")
errt_add_example(example_multi_goal_planner multi_goal_planner.cpp "selected: goal [0-9]+")
errt_add_example(example_exploration_plan exploration_plan.cpp "selected path \\([0-9]+ points\\)")
errt_add_example(example_exploration_mission exploration_mission.cpp "outcome: time_limit")
