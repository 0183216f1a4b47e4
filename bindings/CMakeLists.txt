# Binding tests run against the freshly built library.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME python_binding
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python/tests -v)
  set_tests_properties(python_binding PROPERTIES ENVIRONMENT
    "KPMP_LIBRARY=$<TARGET_FILE:kpmp>;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/python")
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
