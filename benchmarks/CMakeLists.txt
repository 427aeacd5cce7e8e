# Micro-benchmarks (Google Benchmark), gathered in one program: errt_micro_benchmarks.
find_package(benchmark REQUIRED)

add_executable(errt_micro_benchmarks
  MapBenchmarks.cpp
  ExplorationBenchmarks.cpp
  WorldBenchmarks.cpp
  NmpcBenchmarks.cpp
  PlannerScalingBenchmarks.cpp
  BaselineBenchmarks.cpp
  BenchmarkMain.cpp
)
target_include_directories(errt_micro_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
find_package(yaml-cpp REQUIRED)
target_link_libraries(errt_micro_benchmarks PRIVATE errt::errt benchmark::benchmark yaml-cpp errt_build_options)
# The tuning rows of BM_ERRTCallVsRRTstar read the weights of the shipped presets.
target_compile_definitions(errt_micro_benchmarks PRIVATE ERRT_PRESET_DIR="${PROJECT_SOURCE_DIR}/planners/config")

# Soak: 1000 exploration calls on changing maps (resident memory), and two planners in two threads
# (docs/robustness.md). A plain program, not a Google Benchmark.
add_executable(errt_soak SoakTest.cpp)
target_link_libraries(errt_soak PRIVATE errt::errt errt_build_options)
