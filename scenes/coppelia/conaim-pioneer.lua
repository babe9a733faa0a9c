-- conaim-cst's script for the Pioneer P3-DX in CoppeliaSim 4.6+ (see docs/coppeliasim.md).
-- conaim installs it as a simulation script of the robot model (sim.createScript) and calls it
-- over the ZMQ remote API with sim.callScriptFunction:
--   conaim_setup(robot)      finds the motors and the 16 ultrasonic sensors, makes the laser;
--                            returns CoppeliaSim's version, the sonars found and the laser's rays
--   conaim_drive(left, right) sets the wheels' target angular speeds, rad/s
--   conaim_sense()           every reading in one reply: the 8 front sonars (m), the 180 laser
--                            rays (m, index 0 leftmost), the pose {x, y, yaw} and the simulation time (s)
-- The readings are taken after each simulation step (sysCall_sensing), so conaim_sense returns the
-- state the last step left. A sonar or ray that detects nothing reads its range.

local SONAR_RANGE = 1.0     -- the Pioneer model's ultrasonic sensors (thesis 6.3: up to 1 m)
local LASER_RANGE = 10.0    -- thesis 6.3: up to 10 m
local LASER_RAYS = 180      -- thesis 6.3: 180 readings over the front 180 degrees
local LASER_HEIGHT = 0.3    -- the laser sits on top of the body, above the sonars

local robot, leftMotor, rightMotor, laserBase, laserRay
local sonars = {}
local cache

local function findSonar(i)
    -- the 4.x model names its sensors ultrasonicSensor[0..15]; older ones Pioneer_p3dx_ultrasonicSensor1..16
    local h = sim.getObject('./ultrasonicSensor', {proxy = robot, index = i - 1, noError = true})
    if h == -1 then
        h = sim.getObject('./Pioneer_p3dx_ultrasonicSensor' .. i, {proxy = robot, noError = true})
    end
    return h
end

local function findMotor(names)
    for _, n in ipairs(names) do
        local h = sim.getObject('./' .. n, {proxy = robot, noError = true})
        if h ~= -1 then
            return h
        end
    end
    error('the robot has no motor named ' .. table.concat(names, ' or '))
end

local function makeLaser()
    laserBase = sim.createDummy(0.01)
    sim.setObjectAlias(laserBase, 'conaimLaser')
    sim.setObjectParent(laserBase, robot, false)
    sim.setObjectPosition(laserBase, {0, 0, LASER_HEIGHT}, robot)
    sim.setObjectOrientation(laserBase, {0, 0, 0}, robot)
    local options = 1 + 4      -- explicitly handled, no volume display
    local intParams = {0, 0, 0, 0, 0, 0, 0, 0}
    local floatParams = {0, LASER_RANGE, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.001, 0, 0}
    laserRay = sim.createProximitySensor(sim.proximitysensor_ray_subtype, 16, options, intParams, floatParams)
    sim.setObjectAlias(laserRay, 'conaimLaserRay')
    sim.setObjectParent(laserRay, laserBase, false)
    sim.setObjectPosition(laserRay, {0, 0, 0}, laserBase)
    sim.setObjectOrientation(laserRay, {0, math.pi / 2, 0}, laserBase)  -- the ray's z axis along the base's x
end

local function heading(i)
    -- ray i at 90 - (i + 0.5) * 180 / LASER_RAYS degrees, as in conaim's own world
    return math.rad(90.0 - (i - 0.5) * 180.0 / LASER_RAYS)
end

local function read()
    local sonar = {}
    for i = 1, 8 do
        local r, d = sim.readProximitySensor(sonars[i])
        sonar[i] = (r > 0 and d < SONAR_RANGE) and d or SONAR_RANGE
    end
    local laser = {}
    for i = 1, LASER_RAYS do
        sim.setObjectOrientation(laserBase, {0, 0, heading(i)}, robot)
        local r, d = sim.checkProximitySensor(laserRay, sim.handle_all)
        laser[i] = (r > 0 and d < LASER_RANGE) and d or LASER_RANGE
    end
    local p = sim.getObjectPosition(robot, sim.handle_world)
    local m = sim.getObjectMatrix(robot, sim.handle_world)
    local yaw = math.atan(m[5], m[1])
    return {sonar, laser, {p[1], p[2], yaw}, sim.getSimulationTime()}
end

function conaim_setup(robotHandle)
    robot = robotHandle
    leftMotor = findMotor({'leftMotor', 'Pioneer_p3dx_leftMotor'})
    rightMotor = findMotor({'rightMotor', 'Pioneer_p3dx_rightMotor'})
    local found = 0
    for i = 1, 16 do
        local h = findSonar(i)
        if h ~= -1 then
            found = found + 1
            if i <= 8 then
                sonars[i] = h
            end
        end
    end
    if #sonars < 8 then
        error('the robot has ' .. #sonars .. ' of its 8 front ultrasonic sensors')
    end
    -- objects made during a simulation stay when it stops: the next episode's setup finds them
    laserBase = sim.getObject('./conaimLaser', {proxy = robot, noError = true})
    if laserBase ~= -1 then
        laserRay = sim.getObject('./conaimLaserRay', {proxy = laserBase, noError = true})
    end
    if laserBase == -1 or laserRay == -1 then
        makeLaser()
    end
    cache = nil
    return sim.getInt32Param(sim.intparam_program_version), found, LASER_RAYS
end

function conaim_drive(left, right)
    sim.setJointTargetVelocity(leftMotor, left)
    sim.setJointTargetVelocity(rightMotor, right)
end

function conaim_sense()
    if cache == nil then
        cache = read()
    end
    return cache[1], cache[2], cache[3], cache[4]
end

function sysCall_init()
    cache = nil
end

function sysCall_sensing()
    if robot ~= nil then
        cache = read()
    end
end
