# Binding tests run against the freshly built library.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME python_binding
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python/tests -v)
  set_tests_properties(python_binding PROPERTIES ENVIRONMENT
    "KPMP_LIBRARY=$<TARGET_FILE:kpmp>;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/python")
  add_test(NAME python_package
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/python-package
                   -P ${PROJECT_SOURCE_DIR}/tests/check_python_package.cmake)
  # Both install this build (cmake --install writes the build's install_manifest.txt, which the package reads).
  set_tests_properties(python_package PROPERTIES RESOURCE_LOCK cmake_install)
  add_test(NAME binding_parity COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/check_binding_parity.py)
  add_test(NAME python_example
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/examples/plan.py
                   ${PROJECT_SOURCE_DIR}/scenes/holonomic-push.json)
  set_tests_properties(python_example PROPERTIES ENVIRONMENT "KPMP_LIBRARY=$<TARGET_FILE:kpmp>")
endif()

find_program(LUAJIT luajit)
if(LUAJIT)
  add_test(NAME lua_binding COMMAND ${LUAJIT} ${CMAKE_CURRENT_SOURCE_DIR}/lua/tests/test_kpmp.lua)
  add_test(NAME lua_example COMMAND ${LUAJIT} ${CMAKE_CURRENT_SOURCE_DIR}/lua/examples/plan.lua
                                    ${PROJECT_SOURCE_DIR}/scenes/holonomic-push.json)
  set_tests_properties(lua_binding lua_example PROPERTIES ENVIRONMENT "KPMP_LIBRARY=$<TARGET_FILE:kpmp>")
endif()

# One vocabulary: docs/metrics.md's field list against every output (the C header, the JSON, the
# bench's CSV, runs.json and OMPL log, Python and Lua).
if(Python3_EXECUTABLE AND LUAJIT)
  add_test(NAME result_fields
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/check_result_fields.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:kpmp_cli> $<TARGET_FILE:kpmp> ${LUAJIT} ${CMAKE_CURRENT_BINARY_DIR}/result-fields)
endif()
