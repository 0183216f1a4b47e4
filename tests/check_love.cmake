# The LÖVE demo, headless under Xvfb: the holonomic scene rebuilt in LÖVE's own
# physics, a plan made in slices and executed there, the pushed box kicked back
# 40 % into the plan; the closed loop notices the plan no longer reaches the
# goal, plans again from the world as it is, and reaches the goal. A screenshot
# is taken while the replanned plan runs; a blank window has one colour.
file(REMOVE ${SHOT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${LOVE} ${SOURCE}/examples/love --screenshot ${SHOT}
                        --kick
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT EXISTS ${SHOT})
  message(FATAL_ERROR "the LÖVE demo failed (exit ${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "([0-9]+) distinct colours, replanned ([0-9]+) times, goal reached")
  message(FATAL_ERROR "no report, or the goal was not reached:\n${out}")
endif()
if(CMAKE_MATCH_1 LESS 8)
  message(FATAL_ERROR "the screenshot is nearly blank (${CMAKE_MATCH_1} colours)")
endif()
if(CMAKE_MATCH_2 LESS 1)
  message(FATAL_ERROR "the kicked box did not make the demo plan again:\n${out}")
endif()
message(STATUS "${out}")
# The headless bench where libkpmp cannot be found exits non-zero at once, saying why (it used to
# wait on LÖVE's error screen until it was killed).
execute_process(COMMAND ${CMAKE_COMMAND} -E env KPMP_LIBRARY=${SHOT}.no-such-library
                        ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${LOVE} ${SOURCE}/examples/love --closed-loop-bench
                        --seeds 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(rc EQUAL 0 OR NOT err MATCHES "libkpmp not found")
  message(FATAL_ERROR "the headless bench without libkpmp: exit ${rc}\n${out}\n${err}")
endif()
# The arm in the closed loop, rebuilt in LÖVE's physics (its joints, their stops and friction, its
# links' collision filter): seed 1, undisturbed and with the box kicked, must reach the goal. LÖVE's
# Box2D is another build than kpmp's, so the plans depart and the loop must replan to get there.
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${LOVE} ${SOURCE}/examples/love --closed-loop-bench
                        --seeds 1 ${SOURCE}/scenes/arm-push.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the headless bench on the arm failed (exit ${rc}):\n${out}\n${err}")
endif()
foreach(disturbance "none" "box kicked")
  if(NOT out MATCHES "\\| arm-push \\| ${disturbance} \\| [0-9]+/1 \\| 1/1 \\|")
    message(FATAL_ERROR "the arm's closed loop did not reach the goal (${disturbance}):\n${out}\n${err}")
  endif()
endforeach()
message(STATUS "${out}")
