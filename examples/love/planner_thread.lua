-- The planning thread: plans the scene it is given (a JSON text) and sends back
-- progress and the path, so the window stays live. A "cancel" message on the
-- cancel channel stops the solve within one tree expansion.
local libdir, sceneJson, baseDir = ...
package.path = libdir .. "/?.lua;" .. package.path
package.cpath = "/usr/lib/x86_64-linux-gnu/lua/5.1/?.so;" .. package.cpath
require("love.timer")
local kpmp = require("kpmp")
local progress = love.thread.getChannel("kpmp_progress")
local results = love.thread.getChannel("kpmp_result")
local cancel = love.thread.getChannel("kpmp_cancel")
cancel:clear()

local scene, err = kpmp.scene_from_string(sceneJson, baseDir)
if not scene then
  results:push({error = err})
  return
end
local plan, perr = kpmp.plan(scene, {
  planner = "kpiece", mode = "kappa", seed = 1, time_limit = 60, progress_interval = 0.05,
  progress = function(elapsed, propagations)
    progress:push({elapsed = elapsed, propagations = propagations})
    return cancel:pop() ~= nil
  end})
if not plan then
  results:push({error = perr})
  return
end
-- Channels carry tables of simple values: flatten the poses.
local robot, objects = {}, {}
for i, p in ipairs(plan.robot) do
  robot[3 * i - 2], robot[3 * i - 1], robot[3 * i] = p.x, p.y, p.theta
end
for o, trail in ipairs(plan.objects) do
  local flat = {}
  for i, p in ipairs(trail) do
    flat[3 * i - 2], flat[3 * i - 1], flat[3 * i] = p.x, p.y, p.theta
  end
  objects[o] = flat
end
results:push({solved = plan.solved, power = plan.power, duration = plan.path_duration,
              time = plan.planning_time, steps = plan.path_steps, robot = robot, objects = objects})
