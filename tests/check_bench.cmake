# A smoke run of `kpmp bench` (benchmarks are never timed tests): one run per
# configuration with a short limit; the files it writes must exist and parse.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${KPMP} bench ${SOURCE}/scenes/holonomic-push.json --planners kpiece,rrt --runs 1
                        --time-limit 5 --threads 2 --out ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kpmp bench: exit ${rc}\n${out}\n${err}")
endif()
foreach(f runs.csv summary.md holonomic-push.log holonomic-push-power.svg holonomic-push-time.svg
          holonomic-push-success.svg holonomic-push-power-along-path.svg)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "kpmp bench did not write ${f}")
  endif()
endforeach()
file(STRINGS ${WORK}/runs.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 5)  # header + 2 planners x 2 modes
  message(FATAL_ERROR "runs.csv has ${n} lines")
endif()
if(NOT out MATCHES "power k/p")
  message(FATAL_ERROR "no kappa/plain ratio in the summary:\n${out}")
endif()
find_program(STATS ompl_benchmark_statistics)
if(STATS)
  execute_process(COMMAND ${STATS} ${WORK}/holonomic-push.log -d ${WORK}/bench.db RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/bench.db)
    message(FATAL_ERROR "ompl_benchmark_statistics rejected the log:\n${out}\n${err}")
  endif()
endif()
