-- A kpmp scene rebuilt in LÖVE's own physics (love.physics: LÖVE 11's bundled
-- Box2D, another version and build than kpmp's), from the scene's geometry and
-- the "physics" description kpmp gives of its start world (masses, inertia,
-- damping, friction, joints, how the robot's motors act), in metres. It
-- applies a plan's steps (the force, the torques) and measures the world back
-- into a kpmp state, so a plan can be executed, checked and replanned here.
local LoveWorld = {}
LoveWorld.__index = LoveWorld

local function worldPoint(pose, p)
  local c, s = math.cos(pose[3] or 0), math.sin(pose[3] or 0)
  return pose[1] + c * p[1] - s * p[2], pose[2] + s * p[1] + c * p[2]
end

local function newShape(shape)
  if shape.circle then return love.physics.newCircleShape(shape.circle) end
  local flat = {}
  for _, p in ipairs(shape.polygon) do flat[#flat + 1], flat[#flat + 2] = p[1], p[2] end
  return love.physics.newPolygonShape(unpack(flat))
end

--- Builds the world of `geometry` (kpmp.geometry_json decoded) at its start.
function LoveWorld.new(geometry)
  love.physics.setMeter(1)  -- kpmp works in metres
  local self = setmetatable({geometry = geometry, physics = geometry.physics}, LoveWorld)
  local phys = self.physics
  self.world = love.physics.newWorld(0, 0, false)
  self.ground = love.physics.newBody(self.world, 0, 0, "static")
  for _, f in ipairs(geometry.fixed) do
    local body = love.physics.newBody(self.world, f.pose[1], f.pose[2], "static")
    body:setAngle(f.pose[3] or 0)
    love.physics.newFixture(body, newShape(f.shape)):setFriction(phys.fixed_friction)
  end
  self.robot, self.objects, self.floorForce = {}, {}, {}
  local function describe(ref)
    for _, d in ipairs(phys.bodies) do
      if (ref.robot and d.robot == ref.robot) or (ref.object and d.object == ref.object) then return d end
    end
  end
  local function makeBody(shape, pose, d)
    local body = love.physics.newBody(self.world, pose[1], pose[2], "dynamic")
    body:setAngle(pose[3] or 0)
    local fixture = love.physics.newFixture(body, newShape(shape), 1)
    fixture:setFriction(d.friction)
    -- Box2D's filter as kpmp's: an arm's links share a negative group and never meet each other.
    local f = d.filter
    if f then fixture:setFilterData(f.category, f.mask, f.group)
    elseif not d.collides then fixture:setFilterData(1, 0, 0) end
    -- First: Box2D recomputes the mass from the fixtures when rotation is fixed.
    body:setFixedRotation(d.fixed_rotation)
    -- Box2D's inertia here is about the body origin: the centre's plus m c^2.
    local cx, cy = d.local_centre[1], d.local_centre[2]
    body:setMassData(cx, cy, d.mass, d.inertia + d.mass * (cx * cx + cy * cy))
    body:setLinearDamping(d.linear_damping)
    body:setAngularDamping(d.angular_damping)
    body:setBullet(false)
    return body
  end
  for k, b in ipairs(geometry.robot.bodies) do
    self.robot[k] = makeBody(b.shape, b.pose, describe({robot = k - 1}))
    if b.tool then self.tool = k end
  end
  self.objectNames = {}
  for i, m in ipairs(geometry.movable) do
    self.objects[i] = makeBody(m.shape, m.pose, describe({object = i - 1}))
    self.objectNames[i] = m.name
  end
  local function bodyOf(ref)
    if ref == "ground" then return self.ground end
    if ref.robot then return self.robot[ref.robot + 1] end
    return self.objects[ref.object + 1]
  end
  -- kpmp's poses hold each heading wrapped into [-pi, pi): each jointed robot body is unwrapped
  -- against the body it hangs on, so that a joint's angle is the joint's (two headings either side
  -- of pi would stand it 2 pi past its stop, and the limit would swing the body round).
  local chain = {}
  for _, j in ipairs(phys.joints) do
    if (j.type == "revolute" or j.type == "weld") and j.b.robot then chain[#chain + 1] = j end
  end
  table.sort(chain, function(x, y) return x.b.robot < y.b.robot end)
  for _, j in ipairs(chain) do
    local a, b = bodyOf(j.a), bodyOf(j.b)
    local d = b:getAngle() - a:getAngle()
    b:setAngle(a:getAngle() + math.atan2(math.sin(d), math.cos(d)))
  end
  self.jointLimits = {}
  for _, j in ipairs(phys.joints) do
    local a, b = bodyOf(j.a), bodyOf(j.b)
    if j.type == "friction" then
      local x, y = b:getWorldCenter()
      local joint = love.physics.newFrictionJoint(a, b, x, y, false)
      joint:setMaxForce(j.max_force)
      if j.b.object then self.floorForce[j.b.object + 1] = j.max_force end
      joint:setMaxTorque(j.max_torque)
    elseif j.type == "revolute" then
      local xa, ya = a:getWorldPoint(j.anchor_a[1], j.anchor_a[2])
      local xb, yb = b:getWorldPoint(j.anchor_b[1], j.anchor_b[2])
      local joint = love.physics.newRevoluteJoint(a, b, xa, ya, xb, yb, false, j.reference_angle)
      if type(j.limit) == "table" then  -- a JSON null decodes to a non-table
        joint:setLimits(j.limit[1], j.limit[2])
        joint:setLimitsEnabled(true)
        if j.b.robot == 1 then self.steerLimit = j.limit[2] end  -- a car's front tyre: its steering stop
        if j.b.robot then self.jointLimits[j.b.robot + 1] = j.limit end  -- an arm's link: its joint's stops
      end
      if type(j.motor_torque) == "number" then
        joint:setMotorEnabled(true)
        joint:setMotorSpeed(0)
        joint:setMaxMotorTorque(j.motor_torque)
      end
    elseif j.type == "weld" then  -- an arm's end effector on its last link
      local xa, ya = a:getWorldPoint(j.anchor_a[1], j.anchor_a[2])
      local xb, yb = b:getWorldPoint(j.anchor_b[1], j.anchor_b[2])
      love.physics.newWeldJoint(a, b, xa, ya, xb, yb, false, j.reference_angle)
    else
      error("love_world: a joint of type " .. tostring(j.type) .. " this demo cannot rebuild")
    end
  end
  self.dt = phys.time_step
  return self
end

--- Applies one Box2D step of actuation (`force` {x, y}, `torques` list) as the scene's motors say.
function LoveWorld:actuate(force, torques)
  local motors = self.physics.motors
  if motors.kind == "force" then
    self.robot[1]:applyForce(force[1], force[2])
  elseif motors.kind == "car" then
    for k = 1, 4 do
      local tyre = self.robot[k + 1]
      local fx, fy = tyre:getWorldVector(1, 0)
      local rx, ry = tyre:getWorldVector(0, 1)
      local vx, vy = tyre:getLinearVelocity()
      local side = rx * vx + ry * vy
      local ix, iy = -motors.grip_mass * side * rx, -motors.grip_mass * side * ry
      local len = math.sqrt(ix * ix + iy * iy)
      if len > motors.max_lateral_impulse then
        ix, iy = ix * motors.max_lateral_impulse / len, iy * motors.max_lateral_impulse / len
      end
      local cx, cy = tyre:getWorldCenter()
      tyre:applyLinearImpulse(ix, iy, cx, cy)
      local drive = (torques[k] or 0) / motors.wheel_radius - motors.rolling_resistance * (fx * vx + fy * vy)
      tyre:applyForce(drive * fx, drive * fy)
    end
    local steer = torques[5] or 0
    self.robot[2]:applyTorque(steer)
    self.robot[3]:applyTorque(steer)
    self.robot[1]:applyTorque(-2 * steer)
  elseif motors.kind == "joints" then
    for j = 1, #self.robot - 1 do
      local tau = torques[j] or 0
      self.robot[j]:applyTorque(tau)
      if j > 1 then self.robot[j - 1]:applyTorque(-tau) end
    end
  end
end

--- One Box2D step with the robot actuated (no actuation: its motors idle).
function LoveWorld:step(force, torques)
  self:actuate(force or {0, 0}, torques or {})
  self.world:update(self.dt, self.physics.velocity_iterations or 8, self.physics.position_iterations or 3)
end

local function poseOf(body)
  local x, y = body:getPosition()
  return {x = x, y = y, theta = body:getAngle()}
end

local function twistOf(body)
  local vx, vy = body:getLinearVelocity()
  return {vx = vx, vy = vy, w = body:getAngularVelocity()}
end

function LoveWorld:toolPose()
  return poseOf(self.robot[self.tool])
end

function LoveWorld:objectPose(i)
  return poseOf(self.objects[i])
end

--- The linear speed of object i, m/s.
function LoveWorld:objectSpeed(i)
  local vx, vy = self.objects[i]:getLinearVelocity()
  return math.sqrt(vx * vx + vy * vy)
end

--- The index of the object named `name` (as the scene file orders them).
function LoveWorld:objectIndex(name)
  for i, name_i in ipairs(self.objectNames) do
    if name_i == name then return i end
  end
  error("no object named " .. tostring(name))
end

--- The world as it is, written into `state` (a kpmp State of the scene): robot, steering, objects.
function LoveWorld:measure(state)
  local motors = self.physics.motors
  if motors.kind == "joints" then
    local angles, rates = {}, {}
    for j = 1, #self.robot - 1 do
      local a, parent = self.robot[j], self.robot[j - 1]
      angles[j] = a:getAngle() - (parent and parent:getAngle() or 0)
      -- Box2D's joint limits are soft: a link a hair past its stop is at the stop.
      local limit = self.jointLimits[j]
      if limit then angles[j] = math.max(limit[1], math.min(limit[2], angles[j])) end
      rates[j] = a:getAngularVelocity() - (parent and parent:getAngularVelocity() or 0)
    end
    assert(state:set_joints(angles, rates))
  else
    local tool = self.robot[self.tool]
    local pose, v = poseOf(tool), twistOf(tool)
    if motors.kind == "force" then pose.theta, v.w = 0, 0 end
    assert(state:set_robot(pose, v))
    if motors.kind == "car" then
      local chassis = self.robot[1]
      local function rel(k)
        return math.atan2(math.sin(self.robot[k]:getAngle() - chassis:getAngle()),
                          math.cos(self.robot[k]:getAngle() - chassis:getAngle()))
      end
      -- Box2D's joint limits are soft: a tyre a hair past its stop is at the stop.
      local limit = self.steerLimit or math.huge
      local steer = math.max(-limit, math.min(limit, 0.5 * (rel(2) + rel(3))))
      local rate = 0.5 * (self.robot[2]:getAngularVelocity() + self.robot[3]:getAngularVelocity())
                   - chassis:getAngularVelocity()
      assert(state:set_joints({steer}, {rate}))
    end
  end
  for i, body in ipairs(self.objects) do
    assert(state:set_object(i - 1, poseOf(body), twistOf(body)))
  end
  return state
end

--- The largest speed of any body that moves (the robot's and the objects'), m/s.
function LoveWorld:fastest()
  local top = 0
  for _, list in ipairs({self.robot, self.objects}) do
    for _, body in ipairs(list) do
      local vx, vy = body:getLinearVelocity()
      top = math.max(top, math.sqrt(vx * vx + vy * vy))
    end
  end
  return top
end

--- Kicks object `i` along `dir` {x, y} hard enough to slide `distance` m against its floor friction.
function LoveWorld:kick(i, dir, distance)
  local body = self.objects[i]
  local decel = (self.floorForce[i] or 0) / body:getMass()
  local speed = math.sqrt(2 * decel * distance)
  local len = math.sqrt(dir[1] ^ 2 + dir[2] ^ 2)
  local vx, vy = body:getLinearVelocity()
  body:setLinearVelocity(vx + speed * dir[1] / len, vy + speed * dir[2] / len)
end

return LoveWorld
