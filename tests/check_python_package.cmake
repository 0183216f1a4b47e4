# kpmp installed into a scratch prefix (cmake --install), then
# `pip install ./bindings/python` into a fresh virtual environment (no package
# index: the build backend is the package's own); the installed package finds
# the prefix's library with no variable set (the backend records what the
# install put there) and plans the holonomic scene from outside the source tree.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${PYTHON} -m venv ${WORK}/venv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "python3 -m venv failed (Debian: python3-venv): ${err}")
endif()
set(ENV{PIP_DISABLE_PIP_VERSION_CHECK} 1)
execute_process(COMMAND ${WORK}/venv/bin/pip install --no-index ${SOURCE}/bindings/python
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pip install ./bindings/python failed:\n${out}\n${err}")
endif()
unset(ENV{KPMP_LIBRARY})
unset(ENV{LD_LIBRARY_PATH})
execute_process(COMMAND ${WORK}/venv/bin/python -c
  "import kpmp, sys; assert kpmp.__file__.startswith(sys.prefix), kpmp.__file__; assert kpmp._native.lib._name.startswith('${WORK}/prefix/'), kpmp._native.lib._name; s = kpmp.Planner(kpmp.Scene.load('${SOURCE}/scenes/holonomic-push.json'), planner='kpiece', seed=1).solve(time_limit=60); assert s.solved and s.replay_ok; print('planned', s.path_steps, 'steps')"
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package did not plan:\n${out}\n${err}")
endif()
message(STATUS "${out}")
