-- The closed loop measured, headless: for each scene and seed, the first plan
-- (kappa-KPIECE1, planned in slices from the start) executed in LÖVE's physics
-- open loop and closed loop, without and with a scripted disturbance (the box
-- the plan moves most kicked sideways at 0.5 m/s, 40 % into the plan's steps).
-- Prints a table of how often the robot's tool reaches the goal. Planning
-- advances 300 propagations a frame (about 8 ms on the bundled scenes here): a
-- work budget, so the table is the same on any machine.
local LoveWorld = require("love_world")
local Executor = require("executor")

local M = {}

local KICK_DISTANCE, KICK_AT = 0.4, 0.4
local MAX_FRAMES = 3600  -- a minute of the game's time at 60 Hz

-- The object the plan moves farthest, kicked back towards where it was (the plan's objects are poses per state).
function M.kickOf(plan)
  local best, far, dir = 1, -1, {0, 1}
  for i, trail in ipairs(plan.objects) do
    if trail then  -- false: an object the plan's state took out of the world
      local a, b = trail[1], trail[#trail]
      local d = math.sqrt((b.x - a.x) ^ 2 + (b.y - a.y) ^ 2)
      if d > far then best, far, dir = i, d, {a.x - b.x, a.y - b.y} end
    end
  end
  if far < 1e-6 then dir = {0, 1} end
  return best, dir, KICK_DISTANCE
end

local function runOne(kpmp, scene, geometry, seed, closed, kicked, trackFrequency)
  local world = LoveWorld.new(geometry)
  local ex = Executor.new(kpmp, scene, world, {
    closed = closed, budget_propagations = 300, check_every = 1, max_replans = 30, tolerance = 0.05, aim = 1,
    track_frequency = trackFrequency,
    plan = {planner = "kpiece", mode = "kappa", seed = seed, time_limit = 20}})
  local kickedYet, firstPlan = false, nil
  for _ = 1, MAX_FRAMES do
    local phase = ex:frame()
    if phase == "reached" or phase == "failed" then break end
    if ex.plan and not firstPlan then firstPlan = ex.plan end
    -- The kick: once, 40 % into the first plan's steps.
    if kicked and not kickedYet and firstPlan and ex.plan == firstPlan and ex.phase == "executing"
       and ex.step > math.floor(KICK_AT * #firstPlan.steps) then
      world:kick(M.kickOf(firstPlan))
      kickedYet = true
    end
  end
  if os.getenv("KPMP_LOVE_DEBUG") then
    local p = world:toolPose()
    print(("seed %d closed %s kicked %s: %s after %d frames (%d planning), %d replans, tool at %.2f %.2f; %s; check %s"):format(
      seed, tostring(closed), tostring(kicked), ex.phase, ex.frames, ex.planningFrames, ex.replans, p.x, p.y,
      tostring(ex.lastError), ex.lastCheck and ("reaches " .. tostring(ex.lastCheck.reaches_goal) .. " dev " ..
      ex.lastCheck.max_deviation .. " departs " .. ex.lastCheck.departs_at) or "none"))
  end
  return ex.phase == "reached", ex.replans, ex.frames
end

--- scenes: paths; seeds: count; trackFrequency: the executor's track_frequency (nil: its default).
--- Returns the table's rows.
function M.run(kpmp, cjson, scenes, seeds, trackFrequency)
  print("| scene | disturbance | open loop reached | closed loop reached | replans (closed, mean) |")
  print("|---|---|---|---|---|")
  local rows = {}
  for _, path in ipairs(scenes) do
    local scene = assert(kpmp.load_scene(path))
    local geometry = cjson.decode(kpmp.geometry_json(scene))
    for _, kicked in ipairs({false, true}) do
      local open, closed, replans = 0, 0, 0
      for seed = 1, seeds do
        if runOne(kpmp, scene, geometry, seed, false, kicked, trackFrequency) then open = open + 1 end
        local ok, n = runOne(kpmp, scene, geometry, seed, true, kicked, trackFrequency)
        if ok then closed = closed + 1 end
        replans = replans + n
      end
      local row = {scene = kpmp.scene_name(scene), kicked = kicked, open = open, closed = closed, seeds = seeds}
      rows[#rows + 1] = row
      print(("| %s | %s | %d/%d | %d/%d | %.1f |"):format(row.scene, kicked and "box kicked" or "none", open, seeds,
                                                        closed, seeds, replans / seeds))
      io.stdout:flush()
    end
  end
  return rows
end

return M
