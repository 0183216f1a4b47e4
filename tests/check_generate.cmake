# kpmp generate: the same family, count and seed give the same files, byte for
# byte, as the bundled ones; another seed gives another scene; both load.
file(REMOVE_RECURSE ${WORK})
foreach(family corridor goal-ring)
  foreach(n 5 40)
    execute_process(COMMAND ${KPMP} generate ${family} --objects ${n} --seed 1 --out ${WORK}
                    --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl
                    RESULT_VARIABLE rc OUTPUT_QUIET)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "kpmp generate ${family} --objects ${n} failed")
    endif()
    foreach(ext json ttl)
      # The ontology's import names the base by a path relative to its folder: compare the rest.
      file(READ ${WORK}/${family}-${n}.${ext} made)
      file(READ ${SOURCE}/scenes/clutter/${family}-${n}.${ext} bundled)
      string(REGEX REPLACE "owl:imports <[^>]*>" "owl:imports <base>" made "${made}")
      string(REGEX REPLACE "owl:imports <[^>]*>" "owl:imports <base>" bundled "${bundled}")
      if(NOT made STREQUAL bundled)
        message(FATAL_ERROR "${family}-${n}.${ext} differs from scenes/clutter/: not deterministic, or the bundled file is stale")
      endif()
    endforeach()
  endforeach()
  execute_process(COMMAND ${KPMP} generate ${family} --objects 10 --seed 2 --name other --out ${WORK}
                  --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  file(READ ${WORK}/other.json other)
  file(READ ${SOURCE}/scenes/clutter/${family}-10.json seed1)
  if(NOT rc EQUAL 0 OR other STREQUAL seed1)
    message(FATAL_ERROR "${family}: seed 2 failed or gave the seed-1 scene")
  endif()
endforeach()
execute_process(COMMAND ${KPMP} generate goal-ring --objects 128 --out ${WORK}
                --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "do not fit")
  message(FATAL_ERROR "an impossible count must fail with exit 2 and say why: ${rc} ${err}")
endif()
# Without --base-ontology: the repository's copy from the working directory ...
execute_process(COMMAND ${KPMP} generate corridor --objects 5 --out ${WORK}/from-root WORKING_DIRECTORY ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate from the repository root without --base-ontology: ${rc} ${err}")
endif()
# ... else the installed one; with neither, exit 2 naming both places.
execute_process(COMMAND ${KPMP} generate corridor --objects 5 --out ${WORK}/elsewhere WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0 AND NOT (rc EQUAL 2 AND err MATCHES "neither scenes/ontology/kpmp.ttl nor .*share/kpmp/scenes/ontology/kpmp.ttl"))
  message(FATAL_ERROR "generate elsewhere without --base-ontology must use the installed base or name both places: ${rc} ${err}")
endif()
# --robot car: the bundled car, with its scene's goal tolerance, in the same layout.
foreach(family corridor goal-ring)
  execute_process(COMMAND ${KPMP} generate ${family} --objects 20 --robot car --name car-${family} --out ${WORK}
                  --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "kpmp generate ${family} --robot car failed: ${err}")
  endif()
  file(READ ${WORK}/car-${family}.json carJson)
  file(READ ${WORK}/car-${family}.ttl carTtl)
  string(JSON type GET "${carJson}" robot type)
  string(JSON tolerance GET "${carJson}" goal tolerance)
  string(JSON boxes LENGTH "${carJson}" movable)
  if(NOT type STREQUAL "car" OR NOT tolerance EQUAL 0.5 OR NOT boxes EQUAL 20
     OR NOT carTtl MATCHES ":car a owl:NamedIndividual, kp:Robot" OR NOT carTtl MATCHES "--robot car")
    message(FATAL_ERROR "${family} --robot car: robot ${type}, tolerance ${tolerance}, ${boxes} boxes, or the ontology lacks the car")
  endif()
endforeach()
execute_process(COMMAND ${KPMP} generate corridor --robot tank --out ${WORK}
                --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--robot: tank is not disc or car")
  message(FATAL_ERROR "an unknown robot must fail with exit 2 and name it: ${rc} ${err}")
endif()
message(STATUS "kpmp generate is deterministic and its scenes load")
