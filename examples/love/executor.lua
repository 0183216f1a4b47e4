-- Executes kpmp plans in a LoveWorld, one frame at a time. Open loop, it
-- applies the plan's steps and nothing else. Closed loop, every few steps it
-- measures the world, asks kpmp whether the rest of the plan still reaches
-- the goal from there (kpmp.check_from), and when it does not, plans again
-- from the measured world in frame-sized slices (a query advanced by a time
-- budget per frame). Before it plans again the robot idles until the world
-- has nearly come to rest (at most 3 s), so that the world the new plan
-- starts from is still the world when the plan is ready.
local Executor = {}
Executor.__index = Executor

--- options: closed (bool), plan (the options of kpmp.query), budget_ms (per frame), or
--- budget_propagations (per frame: a work budget, so that a run is the same on any machine),
--- check_every (plan steps between checks), max_replans, tolerance (m), aim (the share of the
--- goal's tolerance plans aim within: a plan that ends just inside the goal region leaves no room
--- for a world that differs a little; arrival is judged with the whole tolerance).
--- A scene whose goal places objects (goal.place) keeps that goal: `goal` is nil and `places` lists them.
function Executor.new(kpmp, scene, world, options)
  local self = setmetatable({kpmp = kpmp, scene = scene, world = world, options = options,
                             goal = kpmp.goal(scene), places = kpmp.places(scene),
                             state = assert(kpmp.state_from_scene(scene)),
                             replans = 0, frames = 0, planningFrames = 0, executed = 0, phase = "planning"}, Executor)
  self:beginQuery()  -- the first plan, from the scene's start (at rest)
  return self
end

local PLACED_REST_SPEED = 0.05  -- m/s: a placed object at rest, as kpmp's goal has it (docs/scene-format.md)

--- Is the goal met in the world as it is: the tool at its goal, every object to place resting in its place?
function Executor:goalReached()
  if self.goal then
    local p = self.world:toolPose()
    if math.sqrt((p.x - self.goal.x) ^ 2 + (p.y - self.goal.y) ^ 2) > self.goal.tolerance then return false end
  end
  for _, place in ipairs(self.places) do
    local i = self.world:objectIndex(place.object)
    local o, speed = self.world:objectPose(i), self.world:objectSpeed(i)
    if math.sqrt((o.x - place.x) ^ 2 + (o.y - place.y) ^ 2) > place.tolerance or speed >= PLACED_REST_SPEED then
      return false
    end
  end
  return true
end

local REST_SPEED, MAX_REST_FRAMES = 1e-3, 180  -- at rest: nothing faster than 1 mm/s (at most 3 s)

--- Plans again: first the robot idles until the world is nearly at rest, then a query begins.
function Executor:planFromWorld()
  self.phase, self.restFrames = "stopping", 0
  self.replans = self.replans + 1
end

function Executor:aimedGoal()
  if not self.goal then return nil end  -- objects to place: the scene's own goal
  local g = {}
  for k, v in pairs(self.goal) do g[k] = v end
  g.tolerance = self.goal.tolerance * (self.options.aim or 1)
  return g
end

function Executor:beginQuery(options)
  self.world:measure(self.state)
  local query, err = self.kpmp.query(self.scene, options or self.options.plan, self.state, self:aimedGoal())
  if not query then
    -- The measured world is not a valid start (the robot pressed into a wall): wait a frame and try again.
    self.lastError = err
    self.query = nil
  else
    self.query = query
  end
  self.phase = "planning"
end

-- Steps of the current plan, as Box2D steps: the step's duration in the scene's time step.
local function boxSteps(step, dt)
  return math.max(1, math.floor(step.duration / dt + 0.5))
end

--- One frame: a slice of planning (and one idle Box2D step of the world), or one Box2D step of the plan.
--- Returns the phase: "planning", "executing", "reached" or "failed".
function Executor:frame()
  if self.phase == "reached" or self.phase == "failed" then return self.phase end
  self.frames = self.frames + 1
  if self.phase == "stopping" then
    self.world:step()
    self.restFrames = self.restFrames + 1
    if self.world:fastest() < REST_SPEED or self.restFrames >= MAX_REST_FRAMES then self:beginQuery() end
  elseif self.phase == "planning" then
    self.planningFrames = self.planningFrames + 1
    if not self.query then  -- the measured world was refused as a start
      if self.replans >= self.options.max_replans then self.phase = "failed" else self:planFromWorld() end
      return self.phase
    end
    local status, err = self.query:advance(self.options.budget_propagations or 0, self.options.budget_ms or 0)
    self.world:step()  -- the game's world goes on while kpmp thinks; the robot idles
    if not status then
      -- The world the query began from was refused as a start. Where kappa's rules refuse it (the
      -- robot touches an object outside its mRegions), plain mode's do not: plan that once in plain.
      self.lastError, self.query = err, nil
      if err:find("outside its active mRegions", 1, true) and self.options.plan.mode ~= "plain" then
        local plain = {}
        for k, v in pairs(self.options.plan) do plain[k] = v end
        plain.mode = "plain"
        self:beginQuery(plain)
        self.plainFallbacks = (self.plainFallbacks or 0) + 1
      end
      return self.phase
    end
    if status ~= "running" then
      self.previousPlan = self.plan
      self.plan = assert(self.query:finish())
      self.query = nil
      self.step, self.sub = 1, 0
      self.phase = "executing"
      if self.options.closed and not self:restReachesGoal(0) then
        -- Planned from where the world was when the query began: from now it no longer works.
        if self.replans >= self.options.max_replans then self.phase = "failed" else self:planFromWorld() end
      end
    end
  elseif self.phase == "executing" then
    local s = self.plan.steps[self.step]
    if not s then
      -- The plan is over short of the goal (else "reached" would have ended it).
      if self.options.closed and self.replans < self.options.max_replans then self:planFromWorld()
      else self.phase = "failed" end
      return self.phase
    end
    self.world:step({s.fx, s.fy}, s.torques)
    self.executed = self.executed + 1
    self.sub = self.sub + 1
    if self.sub >= boxSteps(s, self.world.dt) then
      self.step, self.sub = self.step + 1, 0
      if self.options.closed and (self.step - 1) % self.options.check_every == 0 and not self:restReachesGoal(self.step - 1) then
        if self.replans < self.options.max_replans then self:planFromWorld() end
      end
    end
  end
  if self:goalReached() then self.phase = "reached" end
  return self.phase
end

--- Does the rest of the plan, from its step `index`, reach the goal from the world as it is?
function Executor:restReachesGoal(index)
  self.world:measure(self.state)
  local check = self.kpmp.check_from(self.plan, index, self.state, self.options.tolerance)
  self.lastCheck = check
  if os.getenv("KPMP_LOVE_DEBUG") and check and not check.reaches_goal then
    print(("  frame %d: the rest from step %d of %d misses the goal by %.2f m (plan solved %s)"):format(
      self.frames, index, #self.plan.steps, check.goal_distance, tostring(self.plan.solved)))
  end
  return check ~= nil and check.reaches_goal
end

return Executor
