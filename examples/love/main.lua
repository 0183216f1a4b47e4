-- kpmp in a game loop (LÖVE 11): a bundled scene rebuilt in LÖVE's own physics
-- (love_world.lua), a plan made in frame-sized slices (a kpmp query advanced by
-- 8 ms a frame) and executed there, closed loop: every plan step the rest of
-- the plan is checked from the world as it is, and planned again when it no
-- longer reaches the goal (executor.lua, over kpmp's own closed loop). Drag a box with the mouse to disturb
-- it; click elsewhere to set a new goal.
--   love examples/love [SCENE.json] [--screenshot FILE.png [--kick]]
--   love examples/love --closed-loop-bench [--seeds N] [--track-frequency W] [SCENE.json...]
local cjson, kpmp
local LoveWorld, Executor
local app = {}

local function sourceDir()
  return love.filesystem.getSource()
end

-- Workspace to screen: fit the workspace into the window, y up.
local function toScreen(x, y)
  local v = app.view
  return v.ox + (x - v.minx) * v.scale, v.oy - (y - v.miny) * v.scale
end
local function toWorld(sx, sy)
  local v = app.view
  return v.minx + (sx - v.ox) / v.scale, v.miny + (v.oy - sy) / v.scale
end

local function transform(pose, px, py)
  local c, s = math.cos(pose.theta), math.sin(pose.theta)
  return pose.x + c * px - s * py, pose.y + s * px + c * py
end

local function drawShape(shape, pose, mode)
  if shape.circle then
    local sx, sy = toScreen(pose.x, pose.y)
    love.graphics.circle(mode, sx, sy, shape.circle * app.view.scale)
    return
  end
  local flat = {}
  for _, p in ipairs(shape.polygon) do
    local sx, sy = toScreen(transform(pose, p[1], p[2]))
    flat[#flat + 1], flat[#flat + 2] = sx, sy
  end
  if #flat >= 6 then love.graphics.polygon(mode, flat) end
end

local function pose3(p)
  return {x = p[1], y = p[2], theta = p[3] or 0}
end

local function start(path)
  app.scene = assert(kpmp.load_scene(path))
  app.geometry = cjson.decode(kpmp.geometry_json(app.scene))
  app.knowledge = cjson.decode(kpmp.knowledge_json(app.scene))
  local ws = app.geometry.workspace
  local w, h = love.graphics.getDimensions()
  local scale = math.min((w - 40) / (ws.max[1] - ws.min[1]), (h - 90) / (ws.max[2] - ws.min[2]))
  app.view = {minx = ws.min[1], miny = ws.min[2], scale = scale, ox = 20, oy = h - 70}
  app.world = LoveWorld.new(app.geometry)
  -- A frame's planning budget: 8 ms; headless (the test), a work budget, the same on any machine.
  app.executor = Executor.new(kpmp, app.scene, app.world, {
    closed = true, budget_ms = not app.screenshot and 8 or nil, budget_propagations = app.screenshot and 300 or nil,
    check_every = 1, max_replans = 30, tolerance = 0.05, aim = 1,
    plan = {planner = "kpiece", mode = "kappa", seed = 1, time_limit = 30}})
end

function love.load(args)
  local root = sourceDir() .. "/../.."
  package.path = root .. "/bindings/lua/?.lua;" .. sourceDir() .. "/?.lua;" .. package.path
  package.cpath = "/usr/lib/x86_64-linux-gnu/lua/5.1/?.so;" .. package.cpath
  local scenes, seeds, bench = {}, 10, false
  for i = 1, #args do
    if args[i] == "--screenshot" then app.screenshot = args[i + 1]
    elseif args[i] == "--kick" then app.kick = true
    elseif args[i] == "--closed-loop-bench" then bench = true
    elseif args[i] == "--seeds" then seeds = tonumber(args[i + 1])
    elseif args[i] == "--track-frequency" then app.trackFrequency = tonumber(args[i + 1])
    elseif args[i]:match("%.json$") then scenes[#scenes + 1] = args[i] end
  end
  if app.screenshot or bench then
    -- Headless: an error must end the program, not wait in LÖVE's error screen; so this comes
    -- before anything that may fail, libkpmp's loading among them.
    love.errorhandler = function(msg)
      io.stderr:write("error: " .. tostring(msg) .. "\n" .. debug.traceback() .. "\n")
      os.exit(1)
    end
  end
  cjson = require("cjson")
  kpmp = require("kpmp")
  LoveWorld, Executor = require("love_world"), require("executor")
  if bench then
    if #scenes == 0 then
      scenes = {root .. "/scenes/holonomic-push.json", root .. "/scenes/car-push.json", root .. "/scenes/arm-push.json"}
    end
    require("closed_loop_bench").run(kpmp, cjson, scenes, seeds, app.trackFrequency)
    love.event.quit(0)
    return
  end
  start(scenes[1] or root .. "/scenes/holonomic-push.json")
  love.graphics.setBackgroundColor(0.97, 0.97, 0.95)
end

-- The headless test's script: kick the pushed box 40 % into the first plan, as the bench does,
-- then take the screenshot once a replanned plan has run for a while.
local function script()
  local ex = app.executor
  if ex.plan and not app.firstPlan then app.firstPlan = ex.plan end
  if app.kick and not app.kicked and ex.plan == app.firstPlan and ex.phase == "executing"
     and ex.step > math.floor(0.4 * #app.firstPlan.steps) then
    app.world:kick(require("closed_loop_bench").kickOf(app.firstPlan))
    app.kicked = true
  end
  if ex.plan and ex.plan ~= app.firstPlan and ex.phase == "executing" and ex.step > 3 and not app.shotTaken then
    app.shotTaken = true
    love.graphics.captureScreenshot(function(image)
      local w, h = image:getDimensions()
      local colours, seen = 0, {}
      for y = 0, h - 1, 7 do
        for x = 0, w - 1, 7 do
          local r, g, b = image:getPixel(x, y)
          local key = math.floor(r * 31) * 1024 + math.floor(g * 31) * 32 + math.floor(b * 31)
          if not seen[key] then seen[key], colours = true, colours + 1 end
        end
      end
      local f = assert(io.open(app.screenshot, "wb"))
      f:write(image:encode("png"):getString())
      f:close()
      app.colours = colours
    end)
  end
  if ex.phase == "reached" or ex.phase == "failed" or ex.frames > 4000 then
    print(("screenshot %s: %s distinct colours, replanned %d times, goal %s"):format(
      app.screenshot, tostring(app.colours or 0), ex.replans, ex.phase == "reached" and "reached" or "not reached"))
    love.event.quit((ex.phase == "reached" and app.shotTaken) and 0 or 1)
  end
end

function love.update()
  if not app.executor then return end
  if app.drag then
    app.drag:setTarget(toWorld(love.mouse.getPosition()))
  end
  app.executor:frame()
  if app.screenshot then script() end
end

local CLASS_COLOURS = {free = {0.25, 0.45, 0.85}, constrained = {0.9, 0.75, 0.2},
                       too_heavy = {0.55, 0.3, 0.65}, fixed = {0.8, 0.25, 0.2}}

function love.draw()
  if not app.geometry then return end
  local g, ws, ex = app.geometry, app.geometry.workspace, app.executor
  love.graphics.setColor(1, 1, 1)
  local x0, y0 = toScreen(ws.min[1], ws.max[2])
  local x1, y1 = toScreen(ws.max[1], ws.min[2])
  love.graphics.rectangle("fill", x0, y0, x1 - x0, y1 - y0)
  love.graphics.setColor(CLASS_COLOURS.fixed)
  for _, f in ipairs(g.fixed) do drawShape(f.shape, pose3(f.pose), "fill") end
  -- mRegions in each object's frame, where the object is now.
  for i, o in ipairs(app.knowledge.objects) do
    local pose = app.world:objectPose(i)
    love.graphics.setColor(0.3, 0.7, 0.35, 0.3)
    for _, region in ipairs(o.regions) do drawShape({polygon = region.polygon}, pose, "fill") end
  end
  for i, o in ipairs(g.movable) do
    love.graphics.setColor(CLASS_COLOURS[app.knowledge.objects[i].classification] or {0.5, 0.5, 0.5})
    drawShape(o.shape, app.world:objectPose(i), "fill")
  end
  love.graphics.setColor(0.1, 0.6, 0.2)
  if ex.goal then
    local gx, gy = toScreen(ex.goal.x, ex.goal.y)
    love.graphics.circle("line", gx, gy, ex.goal.tolerance * app.view.scale)
  end
  for _, place in ipairs(ex.places) do  -- objects to place: each one's place, a filled disc
    local px, py = toScreen(place.x, place.y)
    love.graphics.setColor(0.1, 0.6, 0.2, 0.25)
    love.graphics.circle("fill", px, py, place.tolerance * app.view.scale)
    love.graphics.setColor(0.1, 0.6, 0.2)
    love.graphics.circle("line", px, py, place.tolerance * app.view.scale)
  end
  -- The plan being executed (the tool's path, from where it began), and the one it replaced, faint.
  -- Segment by segment: a polyline's joins spike where a path turns back on itself.
  local function path(plan)
    local robot = plan.robot
    for k = 2, #robot do
      local x0, y0 = toScreen(robot[k - 1].x, robot[k - 1].y)
      local x1, y1 = toScreen(robot[k].x, robot[k].y)
      love.graphics.line(x0, y0, x1, y1)
    end
  end
  if ex.previousPlan then
    love.graphics.setColor(0.8, 0.3, 0.2, 0.5)
    path(ex.previousPlan)
  end
  if ex.plan then
    love.graphics.setColor(0.2, 0.2, 0.2, 0.8)
    path(ex.plan)
  end
  love.graphics.setColor(0.15, 0.15, 0.15)
  for k, b in ipairs(g.robot.bodies) do
    local body = app.world.robot[k]
    local x, y = body:getPosition()
    drawShape(b.shape, {x = x, y = y, theta = body:getAngle()}, b.tool and "fill" or "line")
  end
  local w, h = love.graphics.getDimensions()
  love.graphics.setColor(0.1, 0.1, 0.1)
  local what = {waiting = "waiting for rest to plan again", planning = "planning in 8 ms slices",
                executing = "executing, checked every step", reached = "goal reached", failed = "gave up",
                ["backing-off"] = "backing off a fixed body"}
  love.graphics.print(("%s (LÖVE's physics): %s; %d replans. Drag a box%s."):format(
    g.name, what[ex.phase] or ex.phase, ex.replans, ex.goal and "; click to set a goal" or ""), 20, h - 50)
  if ex.lastError and ex.lastError ~= "" then
    love.graphics.print("last replan: " .. ex.lastError, 20, h - 30)
  end
end

function love.mousepressed(sx, sy, button)
  if button ~= 1 or not app.world then return end
  local wx, wy = toWorld(sx, sy)
  for _, body in ipairs(app.world.objects) do
    for _, fixture in ipairs(body:getFixtures()) do
      if fixture:testPoint(wx, wy) then
        app.drag = love.physics.newMouseJoint(body, wx, wy)
        app.drag:setMaxForce(20 * body:getMass())
        return
      end
    end
  end
  -- A new goal where the user clicks: plan again from the world as it is (a goal for the tool only;
  -- objects to place keep their places).
  local ex = app.executor
  if not ex.goal then return end
  ex:setGoal({x = wx, y = wy, tolerance = ex.goal.tolerance, heading_tolerance = ex.goal.heading_tolerance})
end

function love.mousereleased()
  if app.drag then
    app.drag:destroy()
    app.drag = nil
  end
end

function love.keypressed(key)
  if key == "escape" then love.event.quit() end
end
