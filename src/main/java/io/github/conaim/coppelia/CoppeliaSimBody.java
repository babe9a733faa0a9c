package io.github.conaim.coppelia;

import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.Sensors;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.SonarHeadings;
import io.github.conaim.sim.PioneerModel;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.OptionalInt;

/**
 * The Pioneer P3-DX in CoppeliaSim behind the mind's capabilities (thesis §6.2): the 8 front of
 * the model's 16 ultrasonic sensors as the {@link io.github.conaim.robot.SonarArray} (range 1 m,
 * index 0 the leftmost, at +90°), a 180-ray laser over the front 180° as the
 * {@link io.github.conaim.robot.LaserScanner} (range 10 m, index 0 leftmost), the model's pose as
 * the {@link io.github.conaim.robot.PoseSensor} and its left and right motors as the
 * {@link io.github.conaim.robot.DifferentialDrive}, over the ZMQ remote API ({@link RemoteApi}).
 *
 * <p>The readings come from a script we ship, {@value #SCRIPT}, which the body installs in the robot
 * model: it reads the sonars and sweeps the laser's ray after every simulation step, and one call,
 * {@code conaim_sense}, returns them all with the pose and the simulation time.
 *
 * <p><b>Stepping.</b> The simulation runs in stepping mode with a time step of the cycle period
 * over {@link CoppeliaSettings#stepsPerCycle()}: one {@link #step()} sends the wheel speeds (only
 * when they changed), advances that many steps and reads the sensors, so a cycle is
 * {@code stepsPerCycle + 1} or {@code + 2} calls, plus the server's wait exchanges of each step.
 *
 * <p><b>Episodes.</b> {@link #reset} stops the simulation, places the robot at the start pose and
 * starts it again; {@link #resetRandom} draws the start pose as conaim's own world of the same
 * scene would ({@link PioneerWorld#resetRandom}: a collision-free pose of the scene's start regions),
 * so a run in CoppeliaSim starts its episodes where the same run in our world does.
 *
 * <p><b>Collision</b> is the thesis's rule, as in our own world: a front sonar reading below
 * {@link PioneerModel#collisionSonarRange()} ends the episode. CoppeliaSim's own collision check is
 * not used. Not thread-safe.
 */
public final class CoppeliaSimBody implements OutsideCommunication, SimulatedBody, AutoCloseable {

    /** The script installed in the robot, on the class path. */
    public static final String SCRIPT = "scenes/coppelia/conaim-pioneer.lua";
    /** The alias of the installed script object. */
    static final String SCRIPT_ALIAS = "conaimScript";
    /** The Pioneer's 8 front sonars and the thesis's 180 laser rays. */
    static final int SONARS = 8;
    static final int LASER_RAYS = 180;

    private final RemoteApi api;
    private final Scene scene;
    private final CoppeliaSettings settings;
    private final PioneerModel model = PioneerModel.P3DX;
    private final PioneerWorld starts;
    private final long version;
    private final long robot;
    private final double robotZ;
    private long script;
    private final Sensor<double[]> sonar;
    private final Sensor<double[]> laser;
    private final Sensor<Pose> pose;
    private final Wheel left = new Wheel("leftWheel");
    private final Wheel right = new Wheel("rightWheel");
    private double sentLeft = Double.NaN;
    private double sentRight = Double.NaN;
    private double[] sonarData = new double[SONARS];
    private double[] laserData = new double[LASER_RAYS];
    private Pose poseData = new Pose(0, 0, 0);
    private double simulationTime;
    private long timeMs;
    private boolean collided;
    private boolean started;
    private int sonarsFound;

    private CoppeliaSimBody(RemoteApi api, Scene scene, CoppeliaSettings settings) {
        this.api = api;
        this.scene = scene;
        this.settings = settings;
        this.starts = new PioneerWorld(scene);
        this.sonar = Sensors.of("sonar", () -> sonarData.clone());
        this.laser = Sensors.of("laser", () -> laserData.clone());
        this.pose = Sensors.of("groundTruth", () -> poseData);
        this.version = api.version();
        if (version < SimConstants.FIRST_VERSION) {
            throw new CoppeliaException("CoppeliaSim " + SimConstants.version(version) + " at " + api.endpoint()
                    + " is older than 4.6.0, the first to speak the remote API's protocol 2");
        }
        stop();
        if (settings.userScene().isPresent()) {
            api.call("sim.loadScene", settings.userScene().get());
        } else {
            new CoppeliaSceneBuilder(api).build(scene, settings.modelFile().orElse(null), settings.robot());
        }
        this.robot = findRobot();
        List<Object> p = api.call("sim.getObjectPosition", robot, SimConstants.HANDLE_WORLD);
        this.robotZ = doubles(p.get(0), 3, "sim.getObjectPosition")[2];
        installScript();
        api.call("sim.setFloatParam", SimConstants.FLOATPARAM_SIMULATION_TIME_STEP,
                scene.world().cyclePeriodMs() / 1000.0 / settings.stepsPerCycle());
    }

    /**
     * Connects to CoppeliaSim, builds {@code scene} there (or loads the user's {@code .ttt} scene),
     * finds the robot and installs the script. The simulation is left stopped until the first reset.
     *
     * @param scene the scene: built in CoppeliaSim, and where random start poses are drawn; its
     *              cycle period is the mind's
     * @throws CoppeliaException naming the endpoint or the call that failed, e.g. when nothing listens
     *                           or the scene has no robot of that name
     */
    public static CoppeliaSimBody open(Scene scene, CoppeliaSettings settings) {
        Objects.requireNonNull(scene, "scene");
        Objects.requireNonNull(settings, "settings");
        RemoteApi api = RemoteApi.connect(settings.endpoint(), settings.timeouts());
        try {
            return new CoppeliaSimBody(api, scene, settings);
        } catch (RuntimeException e) {
            api.close();
            throw e;
        }
    }

    /** @return the script's Lua text, from the class path */
    public static String scriptText() {
        try (InputStream in = CoppeliaSimBody.class.getClassLoader().getResourceAsStream(SCRIPT)) {
            if (in == null) {
                throw new IllegalStateException(SCRIPT + " is not on the class path");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + SCRIPT + ": " + e.getMessage(), e);
        }
    }

    private long findRobot() {
        try {
            return number(api.call("sim.getObject", settings.robot()), "sim.getObject");
        } catch (CoppeliaException.Refused e) {
            throw new CoppeliaException("the CoppeliaSim scene has no robot " + settings.robot() + " (sim.getObject: "
                    + e.remoteMessage() + "); name the Pioneer model's path with --coppelia-robot", e);
        }
    }

    /** Replaces the script a previous run installed, so the robot always runs this version's. */
    private void installScript() {
        long old = number(api.call("sim.getObject", settings.robot() + "/" + SCRIPT_ALIAS, Map.of("noError", true)),
                "sim.getObject");
        if (old != -1) {
            api.call("sim.removeObjects", List.of(old));
        }
        script = number(api.call("sim.createScript", SimConstants.SCRIPTTYPE_SIMULATION, scriptText(), 0, "lua"),
                "sim.createScript");
        api.call("sim.setObjectAlias", script, SCRIPT_ALIAS);
        api.call("sim.setObjectParent", script, robot, true);
    }

    /** Stops the simulation and waits until it has stopped. */
    private void stop() {
        if (number(api.call("sim.getSimulationState"), "sim.getSimulationState") == SimConstants.SIMULATION_STOPPED) {
            return;
        }
        api.call("sim.stopSimulation");
        long deadline = System.nanoTime() + settings.timeouts().call().toNanos();
        while (number(api.call("sim.getSimulationState"), "sim.getSimulationState") != SimConstants.SIMULATION_STOPPED) {
            if (System.nanoTime() > deadline) {
                throw new CoppeliaException("CoppeliaSim at " + api.endpoint() + " did not stop its simulation within "
                        + settings.timeouts().call().toSeconds() + " s");
            }
            Thread.onSpinWait();
        }
        started = false;
    }

    @Override
    public void reset(Pose start, long seed) {
        Objects.requireNonNull(start, "start");
        stop();
        api.call("sim.setObjectPosition", robot, List.of(start.x(), start.y(), robotZ), SimConstants.HANDLE_WORLD);
        api.call("sim.setObjectOrientation", robot, List.of(0.0, 0.0, start.yaw()), SimConstants.HANDLE_WORLD);
        // the server counts stepping levels and clears them when the simulation stops: one per episode
        api.call("sim.setStepping", true);
        api.call("sim.startSimulation");
        started = true;
        List<Object> info = callScript("conaim_setup", robot);
        sonarsFound = info.size() > 1 && info.get(1) instanceof Number n ? n.intValue() : -1;
        left.speed = 0;
        right.speed = 0;
        sentLeft = Double.NaN;
        sentRight = Double.NaN;
        drive();
        timeMs = 0;
        collided = false;
        sense();
    }

    @Override
    public Pose resetRandom(long seed) {
        Pose start = starts.resetRandom(seed);
        reset(start, seed);
        return poseData;
    }

    @Override
    public boolean step() {
        if (!started) {
            throw new IllegalStateException("reset the CoppeliaSim body before stepping it");
        }
        drive();
        for (int k = 0; k < settings.stepsPerCycle(); k++) {
            api.call("sim.step");
        }
        timeMs += scene.world().cyclePeriodMs();
        sense();
        return true;
    }

    private void drive() {
        if (left.speed != sentLeft || right.speed != sentRight) {
            callScript("conaim_drive", left.speed, right.speed);
            sentLeft = left.speed;
            sentRight = right.speed;
        }
    }

    private void sense() {
        List<Object> r = callScript("conaim_sense");
        if (r.size() < 4) {
            throw new CoppeliaException("CoppeliaSim answered conaim_sense with " + r.size()
                    + " values, expected 4 (sonar, laser, pose, time)");
        }
        sonarData = doubles(r.get(0), SONARS, "conaim_sense (sonar)");
        laserData = doubles(r.get(1), LASER_RAYS, "conaim_sense (laser)");
        double[] p = doubles(r.get(2), 3, "conaim_sense (pose)");
        poseData = new Pose(p[0], p[1], p[2]);
        simulationTime = ((Number) r.get(3)).doubleValue();
        if (!collided) {
            for (double v : sonarData) {
                if (v < model.collisionSonarRange()) {
                    collided = true;
                    break;
                }
            }
        }
    }

    private List<Object> callScript(String function, Object... args) {
        Object[] all = new Object[args.length + 2];
        all[0] = function;
        all[1] = script;
        System.arraycopy(args, 0, all, 2, args.length);
        return api.call("sim.callScriptFunction", all);
    }

    private static double[] doubles(Object value, int n, String what) {
        if (!(value instanceof List<?> list) || list.size() != n) {
            throw new CoppeliaException("CoppeliaSim answered " + what + " with " + (value instanceof List<?> l
                    ? l.size() + " values" : String.valueOf(value)) + ", expected " + n + " numbers");
        }
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            if (!(list.get(i) instanceof Number x) || !Double.isFinite(x.doubleValue())) {
                throw new CoppeliaException("CoppeliaSim answered " + what + " with " + list.get(i) + " at index " + i
                        + ", expected a finite number");
            }
            out[i] = x.doubleValue();
        }
        return out;
    }

    private static long number(List<Object> ret, String call) {
        return CoppeliaSceneBuilder.handle(ret, call);
    }

    /** @return CoppeliaSim's version, e.g. {@code 4.6.0} */
    public String coppeliaVersion() {
        return SimConstants.version(version);
    }

    /** @return the ultrasonic sensors the script found on the robot at the last reset (16 on the Pioneer), or -1 */
    public int sonarsFound() {
        return sonarsFound;
    }

    /** @return the simulation time of the last reading, s */
    public double simulationTime() {
        return simulationTime;
    }

    /** @return the connection, for counting its round trips */
    public RemoteApi remoteApi() {
        return api;
    }

    /** @return the settings it runs with */
    public CoppeliaSettings settings() {
        return settings;
    }

    @Override
    public Sensor<double[]> getSonar() {
        return sonar;
    }

    @Override
    public double getSonarRange() {
        return model.sonarRange();
    }

    @Override
    public double[] getSonarBearings() {
        return SonarHeadings.radians();
    }

    @Override
    public Sensor<double[]> getLaser() {
        return laser;
    }

    @Override
    public double getLaserRange() {
        return model.laserRange();
    }

    @Override
    public Sensor<Pose> getGroundTruth() {
        return pose;
    }

    @Override
    public Motor getLeftWheel() {
        return left;
    }

    @Override
    public Motor getRightWheel() {
        return right;
    }

    @Override
    public boolean isCollided() {
        return collided;
    }

    /** @return the scene's cycle period: one {@link #step()} is one mind cycle */
    @Override
    public OptionalInt cyclePeriodMs() {
        return OptionalInt.of(scene.world().cyclePeriodMs());
    }

    @Override
    public long getTimeMs() {
        return timeMs;
    }

    /** Stops the simulation (if the connection still works) and closes the connection. */
    @Override
    public void close() {
        try {
            if (started) {
                stop();
            }
        } catch (CoppeliaException e) {
            // the connection is gone: nothing to stop
        } finally {
            api.close();
        }
    }

    private final class Wheel implements Motor {
        private final String name;
        private double speed;

        Wheel(String name) {
            this.name = name;
        }

        @Override
        public void setSpeed(double s) {
            speed = model.clampWheel(s);
        }

        @Override
        public double getSpeed() {
            return speed;
        }

        @Override
        public String getName() {
            return name;
        }
    }
}
