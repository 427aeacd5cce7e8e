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
# sensor and exploration
# nmpc
# cli

# The installed-package consumer: configure, build and run tests/consumer against an install prefix.
# Run by dev.sh after `cmake --install`; see tests/consumer/CMakeLists.txt.
