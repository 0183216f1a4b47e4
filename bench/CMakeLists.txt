# Benchmarks: programs, never timed tests (CTest runs only a smoke version).
pkg_check_modules(ODE IMPORTED_TARGET ode)
if(ODE_FOUND)
  add_executable(ode_baseline ode_baseline.cpp)
  target_link_libraries(ode_baseline PRIVATE kpmp_core kpmp PkgConfig::ODE)
else()
  message(STATUS "ODE not found: bench/ode_baseline is not built")
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(micro_benchmarks micro_benchmarks.cpp)
  target_compile_definitions(micro_benchmarks PRIVATE KPMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(micro_benchmarks PRIVATE kpmp_core benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: bench/micro_benchmarks is not built")
endif()

# A live world's costs over the C ABI: frame slices and replanning (docs/live-world.md).
find_package(Threads REQUIRED)
add_executable(live_world_bench live_world_bench.cpp)
target_link_libraries(live_world_bench PRIVATE kpmp Threads::Threads)

# Plans in worlds that differ from the model: nominal against robust planning (docs/planners.md).
add_executable(robustness_bench robustness_bench.cpp)
target_link_libraries(robustness_bench PRIVATE kpmp)

# Open against closed loop in drawn worlds: replanning from the measured world (docs/robustness.md).
add_executable(replanning_bench replanning_bench.cpp)
target_link_libraries(replanning_bench PRIVATE kpmp_core)

# κ's cost per Box2D step against plain's, side by side on random trees (issue: cheap reasoning).
add_executable(step_cost step_cost.cpp)
target_link_libraries(step_cost PRIVATE kpmp_core)
