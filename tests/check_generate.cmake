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
# gap: the same seed gives the same files; the doorway is as wide as the turned box across it,
# and 2 to 6 cm more.
foreach(run a b)
  execute_process(COMMAND ${KPMP} generate gap --objects 5 --seed 3 --out ${WORK}/gap-${run}
                  --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "kpmp generate gap failed")
  endif()
endforeach()
file(READ ${WORK}/gap-a/gap-5.json gap_a)
file(READ ${WORK}/gap-b/gap-5.json gap_b)
if(NOT gap_a STREQUAL gap_b)
  message(FATAL_ERROR "kpmp generate gap is not deterministic")
endif()
string(JSON south GET "${gap_a}" fixed 4)
string(JSON north GET "${gap_a}" fixed 5)
string(JSON box GET "${gap_a}" movable 0)
string(JSON south_y GET "${south}" pose 1)
string(JSON south_d GET "${south}" shape depth)
string(JSON north_y GET "${north}" pose 1)
string(JSON north_d GET "${north}" shape depth)
string(JSON theta GET "${box}" pose 2)
# CMake's math has no floating point: Python, where there is one, says whether the doorway fits.
if(PYTHON)
  execute_process(COMMAND ${PYTHON} -c
    "import math; w=(${north_y}-${north_d}/2)-(${south_y}+${south_d}/2); a=0.4*(abs(math.cos(${theta}))+abs(math.sin(${theta}))); exit(0 if 0.02-1e-9<=w-a<=0.06+1e-9 else 1)"
    RESULT_VARIABLE fits)
  if(NOT fits EQUAL 0)
    message(FATAL_ERROR "the doorway does not fit the box it holds: ${south} ${north} ${box}")
  endif()
endif()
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
# Each robot is the bundled scene's: its scene entry but the start, and every value of its
# individuals in the ontology, so the generator's copy cannot drift from the bundled one.
foreach(pair "disc;corridor-5;holonomic-push" "car;car-corridor;car-push")
  list(GET pair 0 robot)
  list(GET pair 1 made)
  list(GET pair 2 bundled)
  file(READ ${WORK}/${made}.json madeJson)
  file(READ ${SOURCE}/scenes/${bundled}.json bundledJson)
  string(JSON madeRobot GET "${madeJson}" robot)
  string(JSON bundledRobot GET "${bundledJson}" robot)
  string(JSON madeRobot REMOVE "${madeRobot}" start)
  string(JSON bundledRobot REMOVE "${bundledRobot}" start)
  string(JSON same EQUAL "${madeRobot}" "${bundledRobot}")
  if(NOT same)
    message(FATAL_ERROR "${robot}: the generated robot ${madeRobot} is not ${bundled}.json's ${bundledRobot}")
  endif()
  file(READ ${WORK}/${made}.ttl madeTtl)
  file(READ ${SOURCE}/scenes/${bundled}.ttl bundledTtl)
  string(FIND "${madeTtl}" "# Light boxes" boxesAt)
  string(SUBSTRING "${madeTtl}" 0 ${boxesAt} robotTtl)
  string(REGEX MATCHALL "kp:has[A-Za-z]+ \"[-0-9.]+\"\\^\\^xsd:double" values "${robotTtl}")
  list(LENGTH values count)
  if(count LESS 4)
    message(FATAL_ERROR "${robot}: only ${count} values in the generated robot's ontology")
  endif()
  foreach(value IN LISTS values)
    string(FIND "${bundledTtl}" "${value}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${robot}: ${value} is not in ${bundled}.ttl")
    endif()
  endforeach()
endforeach()
execute_process(COMMAND ${KPMP} generate corridor --robot tank --out ${WORK}
                --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--robot: tank is not disc or car")
  message(FATAL_ERROR "an unknown robot must fail with exit 2 and name it: ${rc} ${err}")
endif()
message(STATUS "kpmp generate is deterministic and its scenes load")
# The placing families: deterministic by seed, seeds s and s + 1 give other scenes (their streams
# do not overlap), the goal places the crates, and the room grows with the count.
foreach(family relocate sort)
  foreach(seed 1 2)
    foreach(copy a b)
      execute_process(COMMAND ${KPMP} generate ${family} --objects 3 --seed ${seed} --name ${family}-${seed}-${copy}
                      --out ${WORK} --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl
                      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "kpmp generate ${family} --seed ${seed} failed: ${err}")
      endif()
      file(READ ${WORK}/${family}-${seed}-${copy}.json made_${copy})
      string(JSON name_${copy} GET "${made_${copy}}" name)
      string(REPLACE "${name_${copy}}" "" made_${copy} "${made_${copy}}")
    endforeach()
    if(NOT made_a STREQUAL made_b)
      message(FATAL_ERROR "${family} --seed ${seed}: two runs differ")
    endif()
    set(scene_${seed} "${made_a}")
  endforeach()
  if(scene_1 STREQUAL scene_2)
    message(FATAL_ERROR "${family}: seeds 1 and 2 gave the same scene")
  endif()
  string(JSON places LENGTH "${scene_1}" goal place)
  string(JSON first GET "${scene_1}" goal place 0 object)
  if(family STREQUAL "relocate")
    set(expected 1)
  else()
    set(expected 3)
  endif()
  if(NOT places EQUAL expected OR NOT first STREQUAL "crate_0")
    message(FATAL_ERROR "${family}: goal.place lists ${places} objects (${first} first), expected ${expected}")
  endif()
endforeach()
execute_process(COMMAND ${KPMP} generate relocate --objects 100 --name relocate-100 --out ${WORK}
                --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc OUTPUT_QUIET)
file(READ ${WORK}/relocate-100.json big)
string(JSON side GET "${big}" workspace max 0)
string(JSON small GET "${scene_1}" workspace max 0)
if(NOT rc EQUAL 0 OR NOT side GREATER small)
  message(FATAL_ERROR "relocate --objects 100: the room must grow (${side} m against ${small} m)")
endif()
# --shapes mixed: the layout --shapes boxes gives (the same poses), its clutter boxes, circles and
# regular polygons, and the scene loads (generate loads what it writes).
foreach(shapes boxes mixed)
  execute_process(COMMAND ${KPMP} generate corridor --objects 30 --seed 4 --shapes ${shapes} --name c-${shapes}
                  --out ${WORK} --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "kpmp generate corridor --shapes ${shapes} failed")
  endif()
  file(READ ${WORK}/c-${shapes}.json doc_${shapes})
endforeach()
set(kinds "")
foreach(i RANGE 29)
  string(JSON pose_boxes GET "${doc_boxes}" movable ${i} pose)
  string(JSON pose_mixed GET "${doc_mixed}" movable ${i} pose)
  string(JSON type GET "${doc_mixed}" movable ${i} shape type)
  if(NOT pose_boxes STREQUAL pose_mixed)
    message(FATAL_ERROR "--shapes mixed moved object ${i}: ${pose_mixed} against ${pose_boxes}")
  endif()
  list(APPEND kinds ${type})
endforeach()
foreach(type box circle polygon)
  list(FIND kinds ${type} at)
  if(at LESS 0)
    message(FATAL_ERROR "--shapes mixed made no ${type} among 30 objects: ${kinds}")
  endif()
endforeach()
execute_process(COMMAND ${KPMP} generate corridor --shapes round --out ${WORK} RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT "${err}" MATCHES "--shapes needs boxes or mixed, not round")
  message(FATAL_ERROR "--shapes round: exit ${rc}, ${err}")
endif()
# A corridor of 1,024 boxes: longer (8 m of clutter for every 30 boxes), every box inside it.
execute_process(COMMAND ${KPMP} generate corridor --objects 1024 --seed 3 --name long --out ${WORK}/long
                --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kpmp generate corridor --objects 1024 failed")
endif()
file(READ ${WORK}/long/long.json long)
string(JSON length GET "${long}" workspace max 0)
string(JSON boxes LENGTH "${long}" movable)
string(JSON last GET "${long}" movable 1023 pose 0)
if(NOT boxes EQUAL 1024 OR length LESS 270 OR last GREATER length)
  message(FATAL_ERROR "corridor of 1024 boxes: ${boxes} boxes, ${length} m long, a box at x = ${last}")
endif()
# arm-clutter: the bundled arm (its links and ontology), a crate whose goal lies within the arm's
# reach, and small boxes clear of the crate, the goal and the arm's links at the start; the same
# seed gives the same files; a robot cannot be chosen; the scene loads (generate checks it).
foreach(run a b)
  execute_process(COMMAND ${KPMP} generate arm-clutter --objects 12 --seed 5 --out ${WORK}/arm-${run}
                  --base-ontology ${SOURCE}/scenes/ontology/kpmp.ttl RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "kpmp generate arm-clutter failed: ${err}")
  endif()
endforeach()
file(READ ${WORK}/arm-a/arm-clutter-12.json arm_a)
file(READ ${WORK}/arm-b/arm-clutter-12.json arm_b)
file(READ ${WORK}/arm-a/arm-clutter-12.ttl arm_ttl)
if(NOT arm_a STREQUAL arm_b)
  message(FATAL_ERROR "kpmp generate arm-clutter is not deterministic")
endif()
if(NOT arm_ttl MATCHES "kp:hasForceRangeMax \"4.0\"" OR NOT arm_ttl MATCHES ":crate_0 a owl:NamedIndividual")
  message(FATAL_ERROR "arm-clutter's ontology lacks the arm's dynamics or the crate")
endif()
if(PYTHON)
  execute_process(COMMAND ${PYTHON} -c "
import json, math, sys
s = json.load(open(sys.argv[1]))
r = s['robot']
assert r['type'] == 'arm' and len(r['links']) == 3, r
assert s['goal']['object'] == 'crate_0' and s['goal']['tolerance'] == 0.06, s['goal']
bx, by = r['base']
gx, gy = s['goal']['position']
crate = s['movable'][0]
assert crate['name'] == 'crate_0'
reach = sum(l['length'] for l in r['links']) + r['effector']['length']
for x, y in ((gx, gy), crate['pose'][:2]):
    assert math.hypot(x - bx, y - by) < reach - 0.2, (x, y)
pts, a = [(bx, by)], 0.0
for l, k in zip(r['links'], range(3)):
    a += l['start']
    L = l['length'] + (r['effector']['length'] if k == 2 else 0.0)
    pts.append((pts[-1][0] + L * math.cos(a), pts[-1][1] + L * math.sin(a)))
def seg(x, y, p, q):
    dx, dy = q[0] - p[0], q[1] - p[1]
    t = max(0.0, min(1.0, ((x - p[0]) * dx + (y - p[1]) * dy) / (dx * dx + dy * dy)))
    return math.hypot(x - p[0] - t * dx, y - p[1] - t * dy)
boxes = s['movable'][1:]
assert len(boxes) == 12
for b in boxes:
    x, y = b['pose'][:2]
    assert min(seg(x, y, pts[k], pts[k + 1]) for k in range(3)) > 0.1 * math.sqrt(0.5), b
    assert math.hypot(x - gx, y - gy) > 0.15, b
print('arm-clutter ok')
" ${WORK}/arm-a/arm-clutter-12.json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arm-clutter's layout is wrong: ${out}${err}")
  endif()
endif()
execute_process(COMMAND ${KPMP} generate arm-clutter --robot car --out ${WORK}/arm-car
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "its robot is the arm")
  message(FATAL_ERROR "arm-clutter --robot must be refused: ${rc} ${err}")
endif()
execute_process(COMMAND ${KPMP} generate corridor --robot arm --out ${WORK}/corridor-arm
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "arm plans in the arm-clutter family only")
  message(FATAL_ERROR "corridor --robot arm must be refused naming arm-clutter: ${rc} ${err}")
endif()
