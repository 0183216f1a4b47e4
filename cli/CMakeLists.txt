# The command-line tool links against the C ABI only, as any user's program would.
add_executable(kpmp_cli
  main.cpp
  cli_common.cpp
  plan_command.cpp
  plan_options.cpp
  knowledge_command.cpp
  planners_command.cpp
  generate/generate_command.cpp
  generate/generate_families.cpp
  generate/generate_robots.cpp
  generate/generate_files.cpp
  replay_command.cpp
  robustness_command.cpp
  bench/bench_command.cpp
  bench/bench_runner.cpp
  bench/run_fields.cpp
  bench/run_store.cpp
  bench/ompl_log.cpp
  bench/summary.cpp
  bench/stats.cpp
  bench/charts.cpp
  render_command.cpp
  png_export.cpp
  render/svg.cpp
  render/html.cpp
  render/style.cpp)
set_target_properties(kpmp_cli PROPERTIES OUTPUT_NAME kpmp)
target_include_directories(kpmp_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/bench)
find_package(Threads REQUIRED)
# librsvg renders the bench charts to PNG beside their SVG.
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
target_link_libraries(kpmp_cli PRIVATE kpmp Threads::Threads nlohmann_json::nlohmann_json PkgConfig::RSVG)
target_compile_options(kpmp_cli PRIVATE -Wall -Wextra)
# Where `kpmp generate` finds the base vocabulary when run outside the repository (the top
# level installs scenes/ there).
target_compile_definitions(kpmp_cli PRIVATE
  KPMP_INSTALLED_BASE_ONTOLOGY="${CMAKE_INSTALL_FULL_DATADIR}/kpmp/scenes/ontology/kpmp.ttl")
install(TARGETS kpmp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
