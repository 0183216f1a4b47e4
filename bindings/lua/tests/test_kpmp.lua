-- The LuaJIT binding against the real library (run by CTest).
local dir = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = dir .. "/../?.lua;" .. package.path
local kpmp = require("kpmp")
local root = dir .. "/../../.."
local failures = 0

local function check(name, fn)
  local ok, err = pcall(fn)
  print((ok and "ok   " or "FAIL ") .. name .. (ok and "" or (": " .. tostring(err))))
  if not ok then failures = failures + 1 end
end

check("version", function() assert(kpmp.version() == "0.6.0") end)

check("bad scene returns the library's message", function()
  local scene, err = kpmp.scene_from_string('{"format": "kpmp-scene", "version": 1, "name": "x", ' ..
                                            '"workspace": {"min": [0, 0], "max": [1, "a"]}}')
  assert(scene == nil)
  assert(err:find("KPMP_E_SCENE", 1, true) and err:find("workspace.max[1]: expected a number", 1, true), err)
end)

check("plan replays to the goal", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local plan = assert(kpmp.plan(scene, {planner = "kpiece", mode = "kappa", seed = 1, time_limit = 30}))
  assert(plan.exact and plan.replay_ok)
  assert(#plan.robot == plan.path_steps + 1 and #plan.steps == plan.path_steps)
  local last = plan.robot[#plan.robot]
  assert(math.sqrt((last.x - 8.5) ^ 2 + (last.y - 3.0) ^ 2) <= 0.3)
  local sum = 0
  for _, s in ipairs(plan.steps) do sum = sum + s.power end
  assert(math.abs(sum - plan.power) <= 1e-9 * math.abs(plan.power))
end)

check("kappa-first names the winning mode", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local plan = assert(kpmp.plan(scene, {planner = "kpiece", mode = "kappa-first", seed = 2}))
  assert(plan.mode == "kappa" or plan.mode == "plain", plan.mode)
  assert(plan.exact and plan.replay_ok)
  local alone = assert(kpmp.plan(scene, {planner = "kpiece", mode = plan.mode, seed = 2}))
  assert(alone.power == plan.power)
end)

check("the narrow baseline and the path figures", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local plan = assert(kpmp.plan(scene, {planner = "kpiece", mode = "plain-narrow", seed = 1, max_propagations = 40000}))
  assert(plan.exact and plan.replay_ok)
  assert(math.abs(plan.mean_power_w - plan.energy_j / plan.path_duration_s) <= 1e-9 * plan.mean_power_w)
  local peak = 0
  for _, s in ipairs(plan.steps) do peak = math.max(peak, s.power) end
  assert(plan.peak_step_power_w == peak)
  local none, err = kpmp.plan(scene, {mode = "narrow"})
  assert(none == nil and err:find("plain-narrow", 1, true), err)
  local cheap = assert(kpmp.plan(scene, {planner = "kpiece", mode = "plain", seed = 1, shortcut_cost = "power"}))
  assert(cheap.power <= cheap.power_before and cheap.replay_ok)
  local uncut = assert(kpmp.plan(scene, {planner = "kpiece", mode = "plain", seed = 1, shortcut_budget = -1}))
  for name, before in pairs({energy_j = "energy_before_j", mean_power_w = "mean_power_before_w",
                              peak_step_power_w = "peak_step_power_before_w", object_travel_m = "object_travel_before_m",
                              peak_object_speed_m_s = "peak_object_speed_before_m_s",
                              contact_time_s = "contact_time_before_s"}) do
    assert(uncut[before] == uncut[name], name)
  end
  assert(uncut.peak_object_speed_m_s > 0)
  local bad, why = kpmp.plan(scene, {shortcut_cost = "speed"})
  assert(bad == nil and why:find("duration, power or balanced", 1, true), why)
  local even = assert(kpmp.plan(scene, {planner = "kpiece", mode = "plain", seed = 1, shortcut_cost = "balanced"}))
  local share = math.max(even.path_duration_s / even.path_duration_before_s, even.power / even.power_before)
  assert(share <= 1 and even.replay_ok, share)
end)

check("replay checks a result and names its bad field", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local report, err = kpmp.replay_json(scene, '{"mode": "kappa", "controls": [{"control": [0, 1], "steps": 1}]}')
  assert(report == nil and err:find("result.controls[0].control", 1, true), err)
  report = assert(kpmp.replay_json(scene, '{"mode": "plain", "controls": [{"control": [0, 0.5], "steps": 2}]}'))
  assert(report:find('"steps": 2', 1, true) and report:find('"reaches_goal": false', 1, true), report)
end)

check("unknown planner is an error, not a crash", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local plan, err = kpmp.plan(scene, {planner = "prm"})
  assert(plan == nil and err:find("unknown planner", 1, true), err)
end)

check("cdef declares exactly the exported functions", function()
  local source = assert(io.open(dir .. "/../kpmp.lua")):read("*a")
  local declared = {}
  for name in source:gmatch("[%w_%*]+%s+%**(kpmp_[%w_]+)%(") do declared[name] = true end
  local count = 0
  for line in io.lines(root .. "/tests/exported-symbols.txt") do
    if line:match("^kpmp_") then
      count = count + 1
      assert(declared[line], line .. " not declared")
      declared[line] = nil
    end
  end
  assert(next(declared) == nil, "declared but not exported: " .. tostring(next(declared)))
  assert(count > 20)
end)

check("a live world: state, query in slices, the rest checked", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/car-push.json"))
  local state = assert(kpmp.state_from_scene(scene))
  local pose = state:robot()
  assert(state:set_robot({x = pose.x + 0.2, y = pose.y, theta = 0.1}))
  assert(state:joint_count() == 1)
  assert(state:set_joints({0.1}))
  local goal = kpmp.goal(scene)
  goal.y = goal.y - 0.2
  local query = assert(kpmp.query(scene, {planner = "kpiece", mode = "kappa", seed = 2, max_propagations = 60000},
                                  state, goal))
  -- A negative count or index is refused, naming it (the FFI would wrap it into "no limit").
  local none, why = query:advance(-1, 0)
  assert(none == nil and why:find("propagations must be a whole number of 0 or more, got %-1"), why)
  none, why = state:set_object(-1, {x = 0, y = 0})
  assert(none == nil and why:find("index must be"), why)
  local slices, status, work = 0, "running", 0
  while status == "running" do
    status = assert(query:advance(500, 0)); slices = slices + 1
    work = work + assert(query:progress()).last_advance_propagations
  end
  local progress = assert(query:progress())
  assert(progress.propagations == work and progress["end"] == "solved", tostring(progress["end"]))
  local result = assert(query:finish())
  assert(result.solved and result.replay_ok and slices > 1)
  -- Finished within a budget: false while it runs, then the result one finish gives.
  local framed = assert(kpmp.query(scene, {planner = "kpiece", mode = "kappa", seed = 2, max_propagations = 60000},
                                   state, goal))
  assert(framed:finish(0) == false and assert(framed:progress()).propagations == 0)
  none, why = framed:finish(-1)
  assert(none == nil and why:find("milliseconds must be 0"), why)
  local framed_result
  repeat framed_result = framed:finish(5) until framed_result ~= false
  assert(framed_result, "finish within a budget gave no result")
  assert(#framed_result.steps == #result.steps and framed_result.power == result.power)
  assert(#result.robot_bodies == 5 and #result.steps[1].torques == 5)
  local check = assert(kpmp.check_from(result, 0, assert(kpmp.state_from_solution(result, 0))))
  assert(check.reaches_goal and check.departs_at == -1, check.departs_at)
  local own = assert(kpmp.robustness(result, 3))
  assert(own.succeeded == 3 and not own.uncertain and own.goal_distance_max == result.goal_distance, string.format("%d %s %.17g %.17g", own.succeeded, tostring(own.uncertain), own.goal_distance_max, result.goal_distance))
  local spreads = '{"objects": {"ground_friction": {"uniform": [0.8, 1.2], "relative": true}}}'
  local drawn = assert(kpmp.robustness(result, 4, 2, spreads))
  assert(drawn.uncertain and drawn.success_low <= drawn.success_share and drawn.success_share <= drawn.success_high)
  local report = assert(kpmp.robustness_json(scene, kpmp.solution_json(result), 4, 2, spreads))
  assert(report:find('"samples": 4', 1, true), report)
  local none, why = kpmp.robustness(result, 2, 1, '{"robot": {"mass": {"gaussian": -1}}}')
  assert(none == nil and why:find("uncertainty.robot.mass.gaussian", 1, true), why)
  local derived = assert(kpmp.derive(state, goal))
  assert(kpmp.scene_json(derived):find('"steer": 0.1', 1, true))
  local bad = state:copy()
  assert(bad:set_object(0, {x = 6.0, y = 1.3}))
  local ok, err = bad:validate(goal)
  assert(not ok and err:find("movable[0].pose", 1, true), err)
  assert(kpmp.scene_name(derived) == "car-push")
end)

check("objects to place: read, derived, planned, reported", function()
  local plate = assert(kpmp.load_scene(root .. "/scenes/place/crate-plate.json"))
  local places = kpmp.places(plate)
  assert(#places == 1 and places[1].object == "crate" and places[1].x == 7.5 and places[1].tolerance == 0.25)
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local state = assert(kpmp.state_from_scene(scene))
  local derived = assert(kpmp.derive_places(state, {{object = "blue_cube", x = 5.6, y = 2.0, tolerance = 0.2}}))
  local result = assert(kpmp.plan(derived, {planner = "kpiece", max_propagations = 400000, time_limit = 600}))
  assert(result.solved and #result.placed == 1 and result.placed[1].in_place)
  assert(result.placed[1].error <= 0.2 and result.placed[1].heading_error == nil)
  local ok, err = kpmp.derive_places(state, {{object = "blue_cube", x = 5.0, y = 2.6, tolerance = 0.2}})
  assert(not ok and err:find("goal.place[0].position", 1, true), err)
end)

check("an object taken out keeps every index", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local state = assert(kpmp.state_from_scene(scene))
  assert(state:set_present(0, false))
  local derived = assert(kpmp.derive(state))
  local objects = kpmp.objects(derived)
  assert(#objects == 2 and objects[1].name == "blue_cube" and not objects[1].present and objects[2].present)
  local result = assert(kpmp.plan(derived, {planner = "kpiece", mode = "plain", max_propagations = 20000,
                                            time_limit = 60}))
  assert(result.objects[1] == false and math.abs(result.objects[2][1].y - 4.0) < 1e-9)
end)

check("the closed loop executes the plan in an ideal world", function()
  local scene = assert(kpmp.load_scene(root .. "/scenes/holonomic-push.json"))
  local ex = assert(kpmp.executor(scene, {planner = "kpiece", seed = 1, max_propagations = 60000},
                                  {budget_ms = 0, budget_propagations = 2000}))
  local world = assert(kpmp.state_from_scene(scene))
  local c, plan, planned
  for _ = 1, 100000 do
    c = assert(ex:step(world))
    if c.phase ~= "planning" and c.phase ~= "executing" then break end
    if c.phase == "executing" then
      if planned ~= c.replans then plan, planned = assert(ex:plan()), c.replans end
      assert(c.force[1] == plan.steps[c.plan_step + 1].fx)
      world = assert(kpmp.state_from_solution(plan, c.plan_step + 1))
    end
  end
  assert(c.phase == "reached" and c.replans == 0 and c.back_offs == 0, c.phase)
  -- A start against wall_west (the disc's rim 4 mm off it): the loop backs off first.
  local against = assert(kpmp.state_from_scene(scene))
  assert(against:set_robot({x = 0.404, y = 3.0, theta = 0}))
  local backing = assert(kpmp.executor(scene, {planner = "kpiece", seed = 1}, {budget_ms = 0, budget_propagations = 2000},
                                       against))
  assert(assert(backing:step(against)).phase == "backing-off")
  local none, err = kpmp.executor(scene, {planner = "kpiece"}, {aim = 2})
  assert(none == nil and err:find("aim:", 1, true), err)
  none, err = kpmp.executor(scene, {planner = "kpiece"}, {budget = 1})
  assert(none == nil and err:find("no setting budget", 1, true), err)
  none, err = kpmp.executor(scene, {planner = "kpiece"}, {track_frequency = -1})
  assert(none == nil and err:find("track_frequency:", 1, true), err)
  assert(kpmp.executor(scene, {planner = "kpiece"}, {track_frequency = 0}))
end)

print(("%d passed, %d failed"):format(10 - failures, failures))
os.exit(failures == 0 and 0 or 1)
