cmake_minimum_required(VERSION 3.25)
project(errt
  VERSION 0.1.0
  DESCRIPTION "Exploration-RRT: multi-objective exploration planning as an OMPL planner"
  LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(CMakeDependentOption)
include(FeatureSummary)
include(GNUInstallDirs)

option(BUILD_SHARED_LIBS "Build the errt library as a shared library" ON)
option(ERRT_BUILD_TESTS "Build the unit tests" ON)
option(ERRT_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(ERRT_BUILD_EXAMPLES "Build the example programs" ON)
option(ERRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ERRT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ERRT_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only; instruments the library)" OFF)
add_feature_info(ERRT_BUILD_TESTS ERRT_BUILD_TESTS "unit tests (GoogleTest, ctest)")
add_feature_info(ERRT_BUILD_BENCHMARKS ERRT_BUILD_BENCHMARKS "benchmark programs (Google Benchmark)")
add_feature_info(ERRT_BUILD_EXAMPLES ERRT_BUILD_EXAMPLES "example programs")
add_feature_info(ERRT_SANITIZE ERRT_SANITIZE "ASan + UBSan instrumentation")
add_feature_info(ERRT_WARNINGS_AS_ERRORS ERRT_WARNINGS_AS_ERRORS "-Werror")
add_feature_info(ERRT_BUILD_FUZZERS ERRT_BUILD_FUZZERS "libFuzzer targets (clang; ASan + UBSan)")
if(ERRT_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ERRT_BUILD_FUZZERS needs clang (libFuzzer); the C++ compiler is ${CMAKE_CXX_COMPILER_ID}: "
    "configure a new build directory with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Dependencies of the library: the same file is installed and used by errtConfig.cmake.
include(src/errtDependencies.cmake)

# Options shared by every target this project compiles (not exported to consumers).
add_library(errt_build_options INTERFACE)
target_compile_options(errt_build_options INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${ERRT_WARNINGS_AS_ERRORS}>:-Werror>)
if(ERRT_SANITIZE)
  target_compile_options(errt_build_options INTERFACE -fsanitize=address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    # GCC 12's -Wmaybe-uninitialized gives false positives inside libstdc++ (std::regex, std::function) once the
    # sanitizers instrument the code.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(errt_build_options INTERFACE -fsanitize=address,undefined)
endif()
if(ERRT_SANITIZE OR ERRT_BUILD_FUZZERS)
  # Under ASan, Eigen switches to its own offset allocator, while OMPL (built without ASan) frees Eigen matrices
  # with plain free(): the inline Eigen code of one side meets the other's in the same object (a "bad-free" in
  # ~RealVectorRandomLinearProjectionEvaluator). glibc's malloc is 16-byte aligned on x86-64, so tell Eigen so.
  target_compile_definitions(errt_build_options INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(ERRT_BUILD_FUZZERS)
  # Coverage instrumentation for libFuzzer everywhere; the fuzz targets add -fsanitize=fuzzer (tests/fuzz).
  target_compile_options(errt_build_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(errt_build_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(planners)
add_subdirectory(src/cli)
add_subdirectory(docs)

if(ERRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ERRT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(ERRT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(ERRT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

feature_summary(WHAT ENABLED_FEATURES DISABLED_FEATURES)
