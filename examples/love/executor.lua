-- Executes kpmp plans in a LoveWorld, one frame at a time, through kpmp's own closed loop
-- (kpmp.executor, the C ABI's kpmp_executor): each frame the world is measured, the loop says
-- what to apply for one Box2D step (a plan step's force and torques, or nothing while it plans
-- in a budget per frame or waits for the world to come to rest), and the world steps. The
-- policy (check the rest of the plan from the world as it is, plan again from there, the plain
-- fallback for a start kappa's rules refuse) is the kernel's, the same for every host.
local Executor = {}
Executor.__index = Executor

--- options: closed (bool), plan (the options of kpmp.plan), budget_ms (per frame), or
--- budget_propagations (per frame: a work budget, so that a run is the same on any machine),
--- check_every (plan steps between checks), max_replans, tolerance (m), aim (the share of the
--- goal's tolerance plans aim within; arrival is judged with the whole tolerance).
--- A scene whose goal places objects (goal.place) keeps that goal: `goal` is nil and `places` lists them.
function Executor.new(kpmp, scene, world, options)
  local self = setmetatable({kpmp = kpmp, scene = scene, world = world, options = options,
                             goal = kpmp.goal(scene), places = kpmp.places(scene),
                             state = assert(kpmp.state_from_scene(scene)),
                             replans = 0, frames = 0, planningFrames = 0, executed = 0, phase = "planning"}, Executor)
  self:begin(nil)  -- the first plan, from the scene's start (at rest)
  return self
end

--- A loop from the world as it is now to `goal` (nil: the scene's), replacing the one before.
function Executor:begin(goal)
  if goal then self.world:measure(self.state) end
  local o = self.options
  self.loop = assert(self.kpmp.executor(self.scene, o.plan, {
    budget_ms = o.budget_ms or 0, budget_propagations = o.budget_propagations or 0, check_every = o.check_every,
    max_replans = o.max_replans, tolerance = o.tolerance, aim = o.aim or 1, open_loop = not o.closed,
    track_frequency = o.track_frequency},
    goal and self.state or nil, goal))
  self.replansBefore = self.replans
  self.planMade = nil
  self.phase = "planning"
end

--- A new goal for the tool: plan again from the world as it is.
function Executor:setGoal(goal)
  self.goal = goal
  self:begin(goal)
end

--- One frame: one Box2D step of the world, actuated as kpmp's loop says.
--- Returns the phase: "planning", "executing", "waiting", "backing-off", "reached" or "failed".
function Executor:frame()
  if self.phase == "reached" or self.phase == "failed" then return self.phase end
  self.frames = self.frames + 1
  self.world:measure(self.state)
  local c = assert(self.loop:step(self.state))
  self.phase, self.replans = c.phase, self.replansBefore + c.replans
  self.plainFallbacks = c.plain_fallbacks
  if c.phase == "executing" then
    if self.planMade ~= c.replans then  -- a new plan: keep it for drawing (and the one before)
      self.previousPlan, self.plan = self.plan, assert(self.loop:plan())
      self.planMade = c.replans
    end
    self.step = c.plan_step + 1
    self.world:step(c.force, c.torques)
    self.executed = self.executed + 1
  elseif c.phase == "backing-off" then
    self.world:step(c.force, c.torques)  -- a way out of a start no plan may begin from (none while it is sought)
  else
    if c.phase == "planning" then self.planningFrames = self.planningFrames + 1 end
    self.world:step()  -- the game's world goes on while kpmp thinks or waits; the robot idles
  end
  self.lastError = self.loop:problem()
  if os.getenv("KPMP_LOVE_DEBUG") and c.phase ~= self.lastPhase then
    print(("  frame %d: %s (plan step %d, %d replans, %d back-offs) %s"):format(self.frames, c.phase, c.plan_step,
                                                                                 c.replans, c.back_offs, self.lastError))
  end
  self.lastPhase = c.phase
  return self.phase
end

return Executor
