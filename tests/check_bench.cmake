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
if(NOT n EQUAL 7)  # header + 2 planners x 3 modes
  message(FATAL_ERROR "runs.csv has ${n} lines")
endif()
foreach(section "## kappa against plain\n" "## kappa against plain-narrow\n"
                "## kappa against plain, as planned \\(before shortcutting\\)\n"
                "## kappa against plain-narrow, as planned \\(before shortcutting\\)\n" "## Shortcutting\n")
  if(NOT out MATCHES "${section}")
    message(FATAL_ERROR "no \"${section}\" section in the summary:\n${out}")
  endif()
endforeach()
list(GET rows 0 header)
foreach(column mean_power_w peak_step_power_w object_travel_m peak_object_speed_m_s contact_time_s
               mean_power_before_w peak_object_speed_before_m_s object_travel_before_m)
  if(NOT header MATCHES "${column}")
    message(FATAL_ERROR "runs.csv has no column ${column}: ${header}")
  endif()
endforeach()
find_program(STATS ompl_benchmark_statistics)
if(STATS)
  execute_process(COMMAND ${STATS} ${WORK}/holonomic-push.log -d ${WORK}/bench.db RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/bench.db)
    message(FATAL_ERROR "ompl_benchmark_statistics rejected the log:\n${out}\n${err}")
  endif()
endif()
