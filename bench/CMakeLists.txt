# Benchmarks: programs, never timed tests (CTest runs only a smoke version).
pkg_check_modules(ODE IMPORTED_TARGET ode)
if(ODE_FOUND)
  add_executable(ode_baseline ode_baseline.cpp)
  target_link_libraries(ode_baseline PRIVATE kpmp_core kpmp PkgConfig::ODE)
else()
  message(STATUS "ODE not found: bench/ode_baseline is not built")
endif()
