# The LÖVE demo, headless under Xvfb: it plans, draws a few frames, takes a
# screenshot and reports how many colours it holds; a blank window has one.
file(REMOVE ${SHOT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${LOVE} ${SOURCE}/examples/love --screenshot ${SHOT}
                        --click 2.0,1.2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT EXISTS ${SHOT})
  message(FATAL_ERROR "the LÖVE demo failed (exit ${rc}):\n${out}\n${err}")
endif()
# The click plans again, from where the first plan ended, to a goal back in the west room.
if(NOT out MATCHES "([0-9]+) distinct colours, replanned plan solved")
  message(FATAL_ERROR "no screenshot report, or the plan failed:\n${out}")
endif()
if(CMAKE_MATCH_1 LESS 8)
  message(FATAL_ERROR "the screenshot is nearly blank (${CMAKE_MATCH_1} colours)")
endif()
message(STATUS "${out}")
