-- kpmp in a game loop (LÖVE 11): loads a bundled scene through bindings/lua,
-- plans on a LÖVE thread with a progress bar (C cancels), draws the scene with
-- its mRegions (filled: active at the start, outlined: switched off) and plays
-- the plan back; a click sets a new goal and plans again from where things are.
--   love examples/love [SCENE.json] [--screenshot FILE.png] [--click X,Y]
local cjson
local state = {}
local replanTo  -- defined below, with the mouse handling

local function sourceDir()
  return love.filesystem.getSource()
end

local function readFile(path)
  local f = assert(io.open(path, "rb"))
  local text = f:read("*a")
  f:close()
  return text
end

local function dirname(path)
  return path:match("^(.*)/[^/]*$") or "."
end

-- Workspace to screen: fit the workspace into the window, y up.
local function toScreen(x, y)
  local v = state.view
  return v.ox + (x - v.minx) * v.scale, v.oy - (y - v.miny) * v.scale
end
local function toWorld(sx, sy)
  local v = state.view
  return v.minx + (sx - v.ox) / v.scale, v.miny + (v.oy - sy) / v.scale
end

local function transform(pose, px, py)
  local c, s = math.cos(pose[3] or 0), math.sin(pose[3] or 0)
  return pose[1] + c * px - s * py, pose[2] + s * px + c * py
end

local function polygon(pose, points, mode)
  local flat = {}
  for _, p in ipairs(points) do
    local x, y = transform(pose, p[1], p[2])
    local sx, sy = toScreen(x, y)
    flat[#flat + 1], flat[#flat + 2] = sx, sy
  end
  if #flat >= 6 then love.graphics.polygon(mode, flat) end
end

local function outline(body, pose, mode)
  local shape = body.shape
  if shape.circle then
    local sx, sy = toScreen(pose[1], pose[2])
    love.graphics.circle(mode, sx, sy, shape.circle * state.view.scale)
  else
    polygon(pose, shape.polygon, mode)
  end
end

local function loadScene(path, json)
  local kpmp = state.kpmp
  local scene, err = kpmp.scene_from_string(json, dirname(path))
  if not scene then error(err) end
  state.sceneJson, state.scenePath = json, path
  state.sceneDoc = cjson.decode(json)
  state.geometry = cjson.decode(kpmp.geometry_json(scene))
  state.knowledge = cjson.decode(kpmp.knowledge_json(scene))
  local ws = state.geometry.workspace
  local w, h = love.graphics.getDimensions()
  local scale = math.min((w - 40) / (ws.max[1] - ws.min[1]), (h - 90) / (ws.max[2] - ws.min[2]))
  state.view = {minx = ws.min[1], miny = ws.min[2], scale = scale, ox = 20, oy = h - 70}
end

local function startPlanning()
  state.plan, state.progress, state.error, state.frame = nil, {elapsed = 0, propagations = 0}, nil, 1
  if not love.filesystem.getInfo("planner_thread.lua") then error("planner_thread.lua not found") end
  state.thread = love.thread.newThread("planner_thread.lua")
  state.thread:start(state.libdir, state.sceneJson, dirname(state.scenePath))
  state.planning = true
end

function love.load(args)
  local root = sourceDir() .. "/../.."
  state.libdir = root .. "/bindings/lua"
  package.path = state.libdir .. "/?.lua;" .. package.path
  package.cpath = "/usr/lib/x86_64-linux-gnu/lua/5.1/?.so;" .. package.cpath
  cjson = require("cjson")
  state.kpmp = require("kpmp")
  local path = root .. "/scenes/holonomic-push.json"
  for i = 1, #args do
    if args[i] == "--screenshot" then state.screenshot = args[i + 1]
    elseif args[i] == "--click" then  -- "X,Y": a click at that workspace point once the first plan is in
      local x, y = args[i + 1]:match("^([%-%d%.]+),([%-%d%.]+)$")
      state.click = {tonumber(x), tonumber(y)}
    elseif args[i]:match("%.json$") and args[i - 1] ~= "--screenshot" then path = args[i] end
  end
  if state.screenshot then
    -- Headless (the test): an error must end the program, not wait in LÖVE's error screen.
    love.errorhandler = function(msg)
      print("error: " .. tostring(msg) .. "\n" .. debug.traceback())
      os.exit(1)
    end
  end
  loadScene(path, readFile(path))
  love.graphics.setBackgroundColor(0.97, 0.97, 0.95)
  startPlanning()
end

function love.update(dt)
  local progress = love.thread.getChannel("kpmp_progress")
  for _ = 1, progress:getCount() do state.progress = progress:pop() or state.progress end
  local result = love.thread.getChannel("kpmp_result"):pop()
  if result then
    state.planning = false
    if result.error then state.error = result.error else state.plan = result end
    state.clock = 0
    if state.click and state.plan then
      state.frame = math.floor(#state.plan.robot / 3)  -- from where the plan ends
      local click = state.click
      state.click = nil
      replanTo(click[1], click[2])
      state.replanned = true
    end
  end
  local err = state.thread and state.thread:getError()
  if err then state.error, state.planning = err, false end
  if state.plan then
    state.clock = state.clock + dt
    state.frame = math.min(math.floor(#state.plan.robot / 3), 1 + math.floor(state.clock * 10))
  end
  if state.screenshot and (state.plan or state.error) and not state.planning then
    state.shotFrames = (state.shotFrames or 0) + 1
    if state.shotFrames == 30 then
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
        local f = assert(io.open(state.screenshot, "wb"))
        f:write(image:encode("png"):getString())
        f:close()
        print(("screenshot %s: %d x %d, %d distinct colours, %splan %s"):format(
          state.screenshot, w, h, colours, state.replanned and "replanned " or "",
          state.plan and (state.plan.solved and "solved" or "not solved") or "failed"))
        love.event.quit(state.plan and 0 or 1)
      end)
    end
  end
end

local CLASS_COLOURS = {free = {0.25, 0.45, 0.85}, constrained = {0.9, 0.75, 0.2},
                       too_heavy = {0.55, 0.3, 0.65}, fixed = {0.8, 0.25, 0.2}}

local function objectPose(i)
  local start = state.geometry.movable[i].pose
  if not state.plan then return start end
  local trail, k = state.plan.objects[i], state.frame
  return {trail[3 * k - 2], trail[3 * k - 1], trail[3 * k]}
end

function love.draw()
  local g, ws = state.geometry, state.geometry.workspace
  love.graphics.setColor(1, 1, 1)
  local x0, y0 = toScreen(ws.min[1], ws.max[2])
  local x1, y1 = toScreen(ws.max[1], ws.min[2])
  love.graphics.rectangle("fill", x0, y0, x1 - x0, y1 - y0)
  love.graphics.setColor(CLASS_COLOURS.fixed)
  for _, f in ipairs(g.fixed) do outline(f, f.pose, "fill") end
  -- mRegions, in each object's frame, where the object now is.
  local kappa = state.knowledge.kappa_at_start.objects
  for i, o in ipairs(state.knowledge.objects) do
    local pose = objectPose(i)
    for r, region in ipairs(o.regions) do
      local active = kappa[i].regions_active[r]
      love.graphics.setColor(0.3, 0.7, 0.35, active and 0.35 or 0.9)
      polygon(pose, region.polygon, active and "fill" or "line")
    end
  end
  for i, o in ipairs(g.movable) do
    love.graphics.setColor(CLASS_COLOURS[state.knowledge.objects[i].classification] or {0.5, 0.5, 0.5})
    outline(o, objectPose(i), "fill")
  end
  local goal = g.goal
  love.graphics.setColor(0.1, 0.6, 0.2)
  local gx, gy = toScreen(goal.position[1], goal.position[2])
  love.graphics.circle("line", gx, gy, (goal.tolerance or 0.3) * state.view.scale)
  if state.plan then
    love.graphics.setColor(0.2, 0.2, 0.2, 0.6)
    local pts, robot = {}, state.plan.robot
    for k = 1, math.floor(#robot / 3) do
      local sx, sy = toScreen(robot[3 * k - 2], robot[3 * k - 1])
      pts[#pts + 1], pts[#pts + 2] = sx, sy
    end
    if #pts >= 4 then love.graphics.line(pts) end
  end
  local robotBody = g.robot.bodies[1]
  for _, b in ipairs(g.robot.bodies) do if b.tool then robotBody = b end end
  local k = state.frame or 1
  local pose = state.plan and {state.plan.robot[3 * k - 2], state.plan.robot[3 * k - 1], state.plan.robot[3 * k]}
               or robotBody.pose
  love.graphics.setColor(0.15, 0.15, 0.15)
  outline(robotBody, pose, "fill")
  -- Status line and progress bar.
  local w, h = love.graphics.getDimensions()
  love.graphics.setColor(0.1, 0.1, 0.1)
  if state.planning then
    local p = state.progress
    love.graphics.print(("planning %s: %.1f s, %d propagations (C cancels)"):format(g.name, p.elapsed, p.propagations), 20, h - 50)
    love.graphics.rectangle("line", 20, h - 28, w - 40, 12)
    love.graphics.rectangle("fill", 20, h - 28, (w - 40) * math.min(1, p.elapsed / 60), 12)
  elseif state.error then
    love.graphics.print("error: " .. tostring(state.error), 20, h - 50)
  elseif state.plan then
    local p = state.plan
    love.graphics.print(("%s in %.2f s: %d steps, %.1f s, power %.0f W. Click to set a new goal."):format(
      p.solved and "solved" or "not solved", p.time, p.steps, p.duration, p.power), 20, h - 50)
  end
end

function love.keypressed(key)
  if key == "c" and state.planning then love.thread.getChannel("kpmp_cancel"):push("cancel") end
  if key == "escape" then love.event.quit() end
end

-- A new goal where the user clicks; the robot and the objects start where they are now.
function replanTo(wx, wy)
  if state.planning or not state.plan or state.geometry.robot.type == "arm" then return end
  local doc, k, plan = state.sceneDoc, state.frame, state.plan
  doc.robot.start = {plan.robot[3 * k - 2], plan.robot[3 * k - 1], plan.robot[3 * k]}
  for i, m in ipairs(doc.movable) do
    local t = plan.objects[i]
    m.pose = {t[3 * k - 2], t[3 * k - 1], t[3 * k]}
  end
  doc.goal.position, doc.goal.object = {wx, wy}, nil
  local ok, err = pcall(loadScene, state.scenePath, cjson.encode(doc))
  if not ok then state.error = err return end
  startPlanning()
end

function love.mousepressed(x, y, button)
  if button == 1 then replanTo(toWorld(x, y)) end
end
