# `pip install ./bindings/python` into a fresh virtual environment (no package
# index: the build backend is the package's own), then the installed package
# plans the holonomic scene from outside the source tree.
file(REMOVE_RECURSE ${WORK})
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
set(ENV{KPMP_LIBRARY} ${LIBRARY})
execute_process(COMMAND ${WORK}/venv/bin/python -c
  "import kpmp, sys; assert kpmp.__file__.startswith(sys.prefix), kpmp.__file__; s = kpmp.Planner(kpmp.Scene.load('${SOURCE}/scenes/holonomic-push.json'), planner='kpiece', seed=1).solve(time_limit=60); assert s.solved and s.replay_ok; print('planned', s.path_steps, 'steps')"
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package did not plan:\n${out}\n${err}")
endif()
message(STATUS "${out}")
