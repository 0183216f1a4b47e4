# kpmp render: the SVG parses with a real XML parser and shows what it should;
# the animation page is self-contained. With Chromium installed, the page is
# loaded headless and must run without script errors; with Node, its script runs
# against a stand-in DOM. (check_pictures.py checks every bundled scene's legend,
# colours and scale bar.)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${KPMP} render ${SOURCE}/scenes/holonomic-push.json --plan --seed 1 --tree
                        --out ${WORK}/plan.svg --animate ${WORK}/plan.html RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kpmp render failed: ${err}")
endif()
execute_process(COMMAND ${PYTHON} -c "
import sys, xml.etree.ElementTree as ET
ns = {'s': 'http://www.w3.org/2000/svg'}
root = ET.parse(sys.argv[1]).getroot()
ids = {e.get('id') for e in root.iter() if e.get('id')}
need = {'workspace', 'tree', 'goal', 'robot-start', 'robot-path', 'robot-end', 'fixed-wall_south',
        'object-blue_cube', 'object-purple_cube', 'region-blue_cube-0', 'caption'}
missing = need - ids
assert not missing, 'missing elements: %s' % sorted(missing)
inactive = [e for e in root.iter() if (e.get('id') or '').startswith('region-') and e.get('class') == 'inactive']
assert inactive, 'the cubes in their gaps have switched-off regions'
assert len(root.findall('.//s:g[@id=\"robot-path\"]/s:line', ns)) > 10
print('svg ok:', len(ids), 'ids')
" ${WORK}/plan.svg RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the SVG is wrong: ${out}${err}")
endif()
file(READ ${WORK}/plan.html html)
if(html MATCHES "src=\"http|href=\"http|@import|<link ")
  message(FATAL_ERROR "the animation page loads something from outside")
endif()
if(NOT html MATCHES "kpmp-data" OR NOT html MATCHES "requestAnimationFrame")
  message(FATAL_ERROR "the animation page has no data or no player")
endif()
find_program(CHROMIUM NAMES chromium chromium-browser)
if(CHROMIUM)
  execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
                          --disable-background-networking --disable-component-update --disable-sync
                          --user-data-dir=${WORK}/profile --enable-logging=stderr --v=0
                          --screenshot=${WORK}/plan.png --window-size=1000,800 file://${WORK}/plan.html
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(err MATCHES "Uncaught|SyntaxError|TypeError|ReferenceError")
    message(FATAL_ERROR "script errors in the animation page:\n${err}")
  endif()
  if(NOT EXISTS ${WORK}/plan.png)
    message(FATAL_ERROR "chromium took no screenshot:\n${err}")
  endif()
  message(STATUS "chromium loaded the page and took a screenshot")
endif()
# Where Node is installed, the page's script runs against a stand-in DOM (tests/check_animation.js).
find_program(NODE NAMES node nodejs)
if(NODE)
  execute_process(COMMAND ${NODE} ${SOURCE}/tests/check_animation.js ${WORK}/plan.html --expect-push
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the animation page's script fails: ${out}${err}")
  endif()
  message(STATUS "${out}")
endif()
