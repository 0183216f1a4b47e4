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
# The charts: axes on round ticks (a step of 1, 2 or 5 times a power of ten, from 0), whiskers on
# the time and power bars, and one panel per planner along the path.
if(PYTHON)
  execute_process(COMMAND ${PYTHON} -c "
import math, sys, xml.etree.ElementTree as ET
ns = '{http://www.w3.org/2000/svg}'
work = sys.argv[1]
for name in ('power', 'time', 'success'):
    root = ET.parse(f'{work}/holonomic-push-{name}.svg').getroot()
    ticks = [float(t.text) for t in root.iter(ns + 'text') if t.get('text-anchor') == 'end']
    assert ticks[0] == 0 and len(ticks) >= 2, (name, ticks)
    step = ticks[1]
    mantissa = step / 10 ** math.floor(math.log10(step))
    assert any(abs(mantissa - m) < 1e-9 for m in (1, 2, 5)), (name, step)
    assert all(abs(t - k * step) < 1e-9 * max(1, t) for k, t in enumerate(ticks)), (name, ticks)
    whiskers = [p for p in root.iter(ns + 'path') if p.get('class') == 'whisker']
    assert (len(whiskers) > 0) == (name != 'success'), (name, len(whiskers))
for name in ('power', 'time', 'success', 'power-along-path'):
    with open(f'{work}/holonomic-push-{name}.png', 'rb') as f:
        assert f.read(8) == b'\\x89PNG\\r\\n\\x1a\\n', name
root = ET.parse(f'{work}/holonomic-push-power-along-path.svg').getroot()
panels = [g.get('id') for g in root.iter(ns + 'g') if g.get('class') == 'panel']
assert panels == ['panel-kpiece', 'panel-rrt'], panels
print('charts ok')
" ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the charts are wrong: ${out}${err}")
  endif()
endif()
