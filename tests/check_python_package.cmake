# kpmp installed into a scratch prefix (cmake --install), then
# `pip install ./bindings/python` into a fresh virtual environment (no package
# index: the build backend is the package's own), once with the prefix named by
# PKG_CONFIG_PATH and once by CMAKE_PREFIX_PATH at install time; each installed
# package finds the prefix's library with no variable set at run time and plans
# the holonomic scene from outside the source tree. A moved prefix then gives an
# error naming the variables to set.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${out}\n${err}")
endif()
set(ENV{PIP_DISABLE_PIP_VERSION_CHECK} 1)
unset(ENV{KPMP_LIBRARY})
unset(ENV{LD_LIBRARY_PATH})
unset(ENV{PKG_CONFIG_PATH})
unset(ENV{CMAKE_PREFIX_PATH})
# One venv per standard way of naming the prefix at install time, each installed from outside the
# source tree and its build folders.
set(PLAN "import kpmp, sys; assert kpmp.__file__.startswith(sys.prefix), kpmp.__file__; assert kpmp._native.lib._name.startswith('${WORK}/prefix/'), kpmp._native.lib._name; s = kpmp.Planner(kpmp.Scene.load('${SOURCE}/scenes/holonomic-push.json'), planner='kpiece', seed=1).solve(time_limit=60); assert s.solved and s.replay_ok; print('planned', s.path_steps, 'steps')")
foreach(way pkgconfig cmake)
  execute_process(COMMAND ${PYTHON} -m venv ${WORK}/venv-${way} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "python3 -m venv failed (Debian: python3-venv): ${err}")
  endif()
  if(way STREQUAL pkgconfig)
    set(name PKG_CONFIG_PATH)
    set(ENV{PKG_CONFIG_PATH} ${WORK}/prefix/lib/pkgconfig)
  else()
    set(name CMAKE_PREFIX_PATH)
    set(ENV{CMAKE_PREFIX_PATH} ${WORK}/nonexistent:${WORK}/prefix)
  endif()
  execute_process(COMMAND ${WORK}/venv-${way}/bin/pip install --no-index ${SOURCE}/bindings/python
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  unset(ENV{PKG_CONFIG_PATH})
  unset(ENV{CMAKE_PREFIX_PATH})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pip install ./bindings/python with ${name} failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${WORK}/venv-${way}/bin/python -c "${PLAN}"
    WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the package installed with ${name} did not plan:\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ${out}")
endforeach()
# A moved prefix: a clear error naming the variables to set, not another libkpmp found by chance.
file(RENAME ${WORK}/prefix ${WORK}/moved)
execute_process(COMMAND ${WORK}/venv-pkgconfig/bin/python -c "import kpmp"
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no longer where PKG_CONFIG_PATH named it" OR NOT err MATCHES "KPMP_LIBRARY")
  message(FATAL_ERROR "a moved prefix gave no clear error (exit ${rc}):\n${out}\n${err}")
endif()
set(ENV{KPMP_LIBRARY} ${WORK}/moved/lib/libkpmp.so)
execute_process(COMMAND ${WORK}/venv-pkgconfig/bin/python -c "import kpmp; print(kpmp._native.lib._name)"
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "KPMP_LIBRARY did not mend a moved prefix:\n${out}\n${err}")
endif()
message(STATUS "moved prefix: a clear error, and KPMP_LIBRARY mends it")
