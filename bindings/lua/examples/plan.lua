-- Asks libkpmp for a plan the way a game tool would, and prints the path.
-- usage: luajit bindings/lua/examples/plan.lua SCENE.json
local dir = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = dir .. "/../?.lua;" .. package.path
local kpmp = require("kpmp")

local path = arg[1] or error("usage: plan.lua SCENE.json")
local scene, err = kpmp.load_scene(path)
if not scene then
  io.stderr:write("plan.lua: ", err, "\n")
  os.exit(2)
end
for _, o in ipairs(kpmp.objects(scene)) do
  print(("%s: %s, push force %.2f N, %d mRegions"):format(o.name, o.class, o.push_force, o.regions))
end
local plan, perr = kpmp.plan(scene, {planner = "kpiece", mode = "kappa", seed = 1, time_limit = 30})
if not plan then
  io.stderr:write("plan.lua: ", perr, "\n")
  os.exit(2)
end
print(("%s with %s: %d steps, power %.1f W, replay %s"):format(plan.exact and "solved" or "not solved",
      plan.planner, plan.path_steps, plan.power, plan.replay_ok and "ok" or "FAILED"))
for i = 1, #plan.robot, 10 do
  local p, s = plan.robot[i], plan.steps[i]
  print(("  t=%5.1f s  robot (%5.2f, %5.2f)  %s"):format((i - 1) * 0.1, p.x, p.y, s and s.location or "end"))
end
os.exit(plan.exact and 0 or 1)
