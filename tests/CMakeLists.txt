pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# C ABI tests: plain C programs against the shared library, as users link it.
function(kpmp_c_test name)
  add_executable(${name} ${name}.c test_support.c)
  target_link_libraries(${name} PRIVATE kpmp PkgConfig::CMOCKA m)
  target_compile_definitions(${name} PRIVATE KPMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# Kernel tests: C++ against the static core, for what the ABI does not expose.
function(kpmp_core_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kpmp_core PkgConfig::CMOCKA)
  target_compile_definitions(${name} PRIVATE KPMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

kpmp_c_test(test_capi)
kpmp_c_test(test_abi_layouts)
kpmp_c_test(test_place_capi)
kpmp_c_test(test_robustness)
kpmp_c_test(test_path_hashes)
target_include_directories(test_path_hashes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
kpmp_c_test(test_scene_errors)
kpmp_c_test(test_planning)
kpmp_c_test(test_planners)
kpmp_c_test(test_live_world)
kpmp_c_test(test_executor)
kpmp_c_test(test_exit_drain)
kpmp_c_test(test_kappa_first)
kpmp_c_test(test_concurrency)
find_package(Threads REQUIRED)
target_link_libraries(test_concurrency PRIVATE Threads::Threads)
# The C++ header over the shared library, as a C++ user links it.
add_executable(test_cxx_header test_cxx_header.cpp)
target_link_libraries(test_cxx_header PRIVATE kpmp PkgConfig::CMOCKA)
target_compile_definitions(test_cxx_header PRIVATE KPMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(test_cxx_header PRIVATE -std=c++17 -Wall -Wextra -pedantic)
add_test(NAME test_cxx_header COMMAND test_cxx_header)
# Queries of a crowd served round-robin within one budget per frame.
add_executable(example_crowd ${PROJECT_SOURCE_DIR}/examples/c/crowd.c)
target_link_libraries(example_crowd PRIVATE kpmp)
add_test(NAME example_crowd COMMAND example_crowd ${PROJECT_SOURCE_DIR}/scenes/holonomic-push.json 4 2000)
add_executable(example_cpp ${PROJECT_SOURCE_DIR}/examples/cpp/plan.cpp)
target_link_libraries(example_cpp PRIVATE kpmp)
add_test(NAME example_cpp COMMAND example_cpp ${PROJECT_SOURCE_DIR}/scenes/holonomic-push.json kpiece)
kpmp_core_test(test_determinism)
kpmp_core_test(test_culling)
kpmp_core_test(test_state_space)
kpmp_core_test(test_reasoner_index)
kpmp_core_test(test_touch_rules)
kpmp_core_test(test_start_at_rest)
kpmp_core_test(test_place_goal)
kpmp_core_test(test_tool_route)
kpmp_core_test(test_approach_only)
kpmp_core_test(test_uncertainty)
kpmp_core_test(test_knowledge)
kpmp_core_test(test_ontology)
kpmp_core_test(test_robots)
kpmp_core_test(test_back_off)
kpmp_core_test(test_shortcut)
# The bench summary's statistics, compiled from the command-line tool's sources.
add_executable(test_bench_stats test_bench_stats.cpp ${PROJECT_SOURCE_DIR}/cli/bench/stats.cpp)
target_include_directories(test_bench_stats PRIVATE ${PROJECT_SOURCE_DIR}/cli/bench ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_bench_stats PRIVATE PkgConfig::CMOCKA)
add_test(NAME test_bench_stats COMMAND test_bench_stats)
# Its claims tables, on hand-made runs.
add_executable(test_bench_summary test_bench_summary.cpp ${PROJECT_SOURCE_DIR}/cli/bench/summary.cpp
                                  ${PROJECT_SOURCE_DIR}/cli/bench/stats.cpp)
target_include_directories(test_bench_summary PRIVATE ${PROJECT_SOURCE_DIR}/cli/bench ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_bench_summary PRIVATE kpmp PkgConfig::CMOCKA)
add_test(NAME test_bench_summary COMMAND test_bench_summary)

# The shared library exports the C ABI and nothing else.
add_test(NAME exported_symbols
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:kpmp>
                 -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/exported-symbols.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)

# The command line: exit codes and the JSON keys users script against.
add_test(NAME cli_plan_json
         COMMAND ${CMAKE_COMMAND} -DKPMP=$<TARGET_FILE:kpmp_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)

# The public header alone compiles cleanly as C11 and as C++17.
add_executable(header_c11 header_c11.c)
target_link_libraries(header_c11 PRIVATE kpmp)
target_compile_options(header_c11 PRIVATE -std=c11 -Wall -Wextra -pedantic -Werror)
add_executable(header_cxx17 header_cxx17.cpp)
target_link_libraries(header_cxx17 PRIVATE kpmp)
target_compile_options(header_cxx17 PRIVATE -std=c++17 -Wall -Wextra -pedantic -Werror)
add_test(NAME header_c11 COMMAND header_c11)
add_test(NAME header_cxx17 COMMAND header_cxx17)

# A user's program built against the installed library, both ways.
add_test(NAME install_and_use
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_and_use PROPERTIES RESOURCE_LOCK cmake_install)

add_test(NAME planners_doc
         COMMAND ${CMAKE_COMMAND} -DKPMP=$<TARGET_FILE:kpmp_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_planners_doc.cmake)


find_package(Python3 COMPONENTS Interpreter)
add_test(NAME bench_smoke
         COMMAND ${CMAKE_COMMAND} -DKPMP=$<TARGET_FILE:kpmp_cli> -DSOURCE=${PROJECT_SOURCE_DIR} -DPYTHON=${Python3_EXECUTABLE}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench-smoke -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.cmake)

# bench/step_cost runs and prints its table (a smoke run: its figures come from the campaign).
add_test(NAME step_cost_smoke
         COMMAND $<TARGET_FILE:step_cost> --rounds 1 --propagations 40 ${PROJECT_SOURCE_DIR}/scenes/holonomic-push.json
                 ${PROJECT_SOURCE_DIR}/scenes/arm-push.json)
set_tests_properties(step_cost_smoke PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| holonomic-push \\|[^\n]*\n\\| arm-push \\| [0-9]")

add_test(NAME generate_scenes
         COMMAND ${CMAKE_COMMAND} -DKPMP=$<TARGET_FILE:kpmp_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DPYTHON=${Python3_EXECUTABLE}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generate-check -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generate.cmake)
if(Python3_FOUND)
  add_test(NAME bench_shards
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_shards.py $<TARGET_FILE:kpmp_cli>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bench-shards)
  add_test(NAME include_graph
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_include_graph.py ${PROJECT_SOURCE_DIR}/src)
  add_test(NAME render_pictures
           COMMAND ${CMAKE_COMMAND} -DKPMP=$<TARGET_FILE:kpmp_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DPYTHON=${Python3_EXECUTABLE} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render-check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render.cmake)
  add_test(NAME render_legends
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_pictures.py $<TARGET_FILE:kpmp_cli>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render-legends)
endif()

# The LÖVE demo (examples/love), headless, where LÖVE and Xvfb are installed.
find_program(LOVE_EXECUTABLE love)
find_program(XVFB_RUN xvfb-run)
if(LOVE_EXECUTABLE AND XVFB_RUN)
  add_test(NAME love_demo
           COMMAND ${CMAKE_COMMAND} -DLOVE=${LOVE_EXECUTABLE} -DXVFB_RUN=${XVFB_RUN} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DSHOT=${CMAKE_CURRENT_BINARY_DIR}/love-demo.png -P ${CMAKE_CURRENT_SOURCE_DIR}/check_love.cmake)
  set_tests_properties(love_demo PROPERTIES ENVIRONMENT "KPMP_LIBRARY=$<TARGET_FILE:kpmp>")
endif()
