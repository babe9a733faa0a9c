package io.github.conaim.sim;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Obstacle;
import io.github.conaim.sim.scene.RobotRole;
import io.github.conaim.sim.scene.RobotSpec;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneShapes;
import io.github.conaim.sim.scene.StartRegion;
import io.github.conaim.sim.scene.Wall;
import io.github.conaim.sim.scene.WorldSettings;
import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.dyn4j.collision.broadphase.CollisionItemAABBProducer;
import org.dyn4j.collision.broadphase.CollisionItemBroadphaseDetectorAdapter;
import org.dyn4j.collision.broadphase.CollisionItemBroadphaseFilter;
import org.dyn4j.collision.broadphase.DynamicAABBTree;
import org.dyn4j.collision.broadphase.StaticValueAABBExpansionMethod;
import org.dyn4j.collision.narrowphase.Gjk;
import org.dyn4j.dynamics.Body;
import org.dyn4j.dynamics.BodyFixture;
import org.dyn4j.dynamics.ContinuousDetectionMode;
import org.dyn4j.dynamics.Settings;
import org.dyn4j.dynamics.contact.ContactConstraint;
import org.dyn4j.geometry.Convex;
import org.dyn4j.geometry.MassType;
import org.dyn4j.geometry.Polygon;
import org.dyn4j.geometry.Segment;
import org.dyn4j.geometry.Transform;
import org.dyn4j.geometry.Vector2;
import org.dyn4j.world.World;

/**
 * The top-down dyn4j world of a {@link Scene}: static walls and obstacles, the attentive Pioneer
 * and any Braitenberg Pioneers (SPEC §3).
 *
 * <p><b>Time.</b> {@link #step()} advances one cognitive cycle ({@code cyclePeriodMs}, default 100 ms)
 * as {@code subSteps} fixed physics steps (default 4 × 25 ms), then senses. No wall clock is read.
 *
 * <p><b>Bodies.</b> All walls and obstacles are fixtures of one static body, in scene order: walls
 * and the edges of boxes and polygons as dyn4j segments, cylinders as circles; each robot is one
 * dynamic rectangle. (dyn4j's step costs about 0.1 µs per body even for static ones, so one scenery
 * body makes a 25 ms step ~35% cheaper. Boxes as outlines: see {@link #addScenery}.)
 *
 * <p><b>Determinism.</b> Continuous collision detection and at-rest detection are off, fixtures and
 * bodies are added in scene order (walls, obstacles, robots), and every {@link #reset} rebuilds the dyn4j
 * world from the same bodies, so no broad-phase tree or warm-start state survives from an earlier
 * episode: the same start pose and seed give bit-identical trajectories, whatever ran before.
 *
 * <p><b>Collision</b> (SPEC §3): the attentive robot collides when its body touches any other body
 * during a sub-step, or when a front sonar's noise-free reading is below
 * {@link PioneerModel#collisionSonarRange()} after a cycle. The flag stays set until the next reset.
 *
 * <p>Not thread-safe.
 */
public final class PioneerWorld {

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(PioneerWorld.class);

    /** A start pose must see nothing nearer than this on the laser (SPEC §6), m. */
    public static final double START_CLEARANCE = 0.5;
    /** Start-pose draws before giving up. */
    public static final int MAX_START_ATTEMPTS = 100_000;
    /** Where robots wait, far out of every sensor's range, while start poses are drawn. */
    private static final double PARK = 1.0e4;

    private final Scene scene;
    private final PioneerModel model;
    private final WorldSettings settings;
    private final SensingMode mode;
    private final BraitenbergController braitenberg = BraitenbergController.V_REP;
    private final Gjk raycastDetector = new Gjk();

    /** One static body holds every wall and obstacle: dyn4j's per-body cost per step is large. */
    private final Body scenery = new Body();
    private final Map<BodyFixture, String> labels = new IdentityHashMap<>();
    /** Walls and obstacles as solid shapes in world coordinates, for the overlap checks. */
    private final List<Convex> solids = new ArrayList<>();
    private final List<String> solidLabels = new ArrayList<>();
    private final List<Pioneer> robots = new ArrayList<>();
    private final Pioneer attentive;
    private final Map<Pioneer, Boolean> touched = new IdentityHashMap<>();
    /** Bumper, microphones, moving objects and touch sources of the attentive robot. */
    private final BumperRing bumperRing = new BumperRing(BumperRing.DEFAULT_SEGMENTS);
    private final MicrophonePair microphones = MicrophonePair.P3DX;
    private final StimulusField stimuli;

    private World<Body> world;
    private RangeSensing sensing;
    private Dyn4jRaycastSensing reference;

    private long timeMs;
    private boolean collided;
    private String collisionCause = "";
    private SplittableRandom noise = new SplittableRandom(0);
    private final double[] noisySonar;
    private final double[] noisyLaser;
    private final double[] wheels = new double[2];
    private final double[] scratchLaser;

    /** Builds the world of {@code scene} with the SPEC robot and the cached sensing path, reset with seed 0. */
    public PioneerWorld(Scene scene) {
        this(scene, PioneerModel.P3DX, SensingMode.CACHED, 0L);
    }

    /**
     * Builds the world and resets it with {@code seed} (robots without a pose in the scene get a
     * random start pose).
     *
     * @param scene the validated scene
     * @param model the robot model for every Pioneer
     * @param mode  which sensing path feeds the readings
     * @param seed  the seed of the first reset
     */
    public PioneerWorld(Scene scene, PioneerModel model, SensingMode mode, long seed) {
        this.scene = scene;
        this.model = model;
        this.settings = scene.world();
        this.mode = mode;
        List<Wall> walls = scene.walls();
        for (int i = 0; i < walls.size(); i++) {
            addScenery(SceneShapes.wall(walls.get(i)), new Transform(), "wall $.walls[" + i + "]");
        }
        List<Obstacle> obstacles = scene.obstacles();
        for (int i = 0; i < obstacles.size(); i++) {
            Obstacle o = obstacles.get(i);
            addScenery(SceneShapes.obstacle(o), SceneShapes.transform(o),
                    "obstacle $.obstacles[" + i + "]" + (o.name().isEmpty() ? "" : " \"" + o.name() + "\""));
        }
        Pioneer a = null;
        for (RobotSpec r : scene.robots()) {
            Pioneer p = new Pioneer(r.name(), r.role(), r.fixed(), r.rgb(), model);
            robots.add(p);
            labels.put(p.body.getFixture(0), "robot \"" + r.name() + "\"");
            if (r.role() == RobotRole.ATTENTIVE) {
                a = p;
            }
        }
        if (a == null) {
            throw new IllegalArgumentException(scene.source() + ": scene has no attentive robot");
        }
        attentive = a;
        stimuli = new StimulusField(scene.stimuli(), model, bumperRing, microphones);
        noisySonar = new double[model.sonarCount()];
        noisyLaser = new double[model.laserRays()];
        scratchLaser = new double[model.laserRays()];
        RobotSpec spec = scene.attentive();
        if (spec.pose().isPresent()) {
            reset(spec.pose().get(), seed);
        } else {
            resetRandom(seed);
        }
    }

    /**
     * Adds {@code shape}, placed by {@code t}, to the scenery body (whose transform stays the
     * identity). A polygon goes in as one segment per edge: its outline is all a robot outside it
     * can touch or see, and dyn4j ray-casts segments exactly where it ray-casts polygons with an
     * iterative GJK that stops up to ~1.2e-4 m short (and reports hits within that distance of
     * corners the ray misses).
     */
    private void addScenery(Convex shape, Transform t, String label) {
        shape.rotate(t.getRotationAngle());
        shape.translate(t.getTranslationX(), t.getTranslationY());
        solids.add(shape);
        solidLabels.add(label);
        if (shape instanceof Polygon poly) {
            Vector2[] v = poly.getVertices();
            for (int k = 0; k < v.length; k++) {
                addFixture(new Segment(v[k].copy(), v[(k + 1) % v.length].copy()), label);
            }
        } else {
            addFixture(shape, label);
        }
    }

    private void addFixture(Convex shape, String label) {
        BodyFixture f = scenery.addFixture(shape);
        f.setRestitution(0.0);
        scenery.setMass(MassType.INFINITE);
        labels.put(f, label);
    }

    /** Creates a fresh dyn4j world holding the same bodies, in the same order. */
    private void rebuild() {
        if (world != null) {
            world.removeAllBodiesAndJoints();
        }
        World<Body> w = new World<>(robots.size() + 1, 1);
        // dyn4j's default broad phase (the same tree, filter, producer and 0.2 m expansion), but only
        // moving fixtures are refreshed each step.
        w.setBroadphaseDetector(new CollisionItemBroadphaseDetectorAdapter<>(new MovingItemsBroadphase(
                new DynamicAABBTree<>(new CollisionItemBroadphaseFilter<>(), new CollisionItemAABBProducer<>(),
                        new StaticValueAABBExpansionMethod<>(0.2), robots.size() + 64))));
        w.getBroadphaseDetector().setUpdateTrackingEnabled(true);
        w.setGravity(0.0, 0.0);
        Settings s = w.getSettings();
        // Despite its name, dyn4j's "step frequency" is the step's duration in seconds.
        s.setStepFrequency(settings.subStepSeconds());
        // CCD iterates an identity-hashed map: off for reproducible runs.
        s.setContinuousDetectionMode(ContinuousDetectionMode.NONE);
        s.setAtRestDetectionEnabled(false);
        w.setRaycastDetector(raycastDetector);
        if (scenery.getFixtureCount() > 0) {
            w.addBody(scenery);
        }
        for (Pioneer p : robots) {
            w.addBody(p.body);
        }
        for (Body b : stimuli.bodies()) {
            w.addBody(b);
        }
        world = w;
        reference = new Dyn4jRaycastSensing(w);
        if (mode == SensingMode.DYN4J) {
            sensing = reference;
        } else if (!(sensing instanceof CachedRaycastSensing c && c.rebind(w))) {
            sensing = new CachedRaycastSensing(w, robots);
        }
    }

    /**
     * Starts an episode: the attentive robot at {@code start}, other robots at their scene poses
     * (or drawn from the start regions with {@code seed}), wheels stopped, time 0, collision
     * cleared, noise reseeded, sensors read.
     *
     * @throws IllegalArgumentException if {@code start} overlaps a body
     */
    public void reset(Pose start, long seed) {
        java.util.Objects.requireNonNull(start, "start");
        SplittableRandom rng = new SplittableRandom(seed);
        beginReset();
        place(attentive, start);
        if (overlapsAnything(attentive)) {
            throw new IllegalArgumentException("the attentive robot at (" + start.x() + ", " + start.y() + ", "
                    + start.yaw() + ") overlaps " + overlapping(attentive) + " of " + scene.source());
        }
        placeOthers(rng);
        endReset(rng);
    }

    /**
     * Starts an episode from a random collision-free start pose (uniform over the start regions by
     * area, uniform yaw, nearest laser hit at least {@link #START_CLEARANCE}).
     *
     * @return the attentive robot's start pose, as its ground truth reports it
     * @throws IllegalStateException if no such pose is found
     */
    public Pose resetRandom(long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        beginReset();
        Pose start = drawStart(attentive, rng);
        placeOthers(rng);
        endReset(rng);
        return start;
    }

    private void beginReset() {
        rebuild();
        stimuli.reset(world);
        timeMs = 0;
        collided = false;
        collisionCause = "";
        for (int i = 0; i < robots.size(); i++) {
            Pioneer p = robots.get(i);
            p.setWheels(0, 0);
            touched.put(p, false);
            place(p, new Pose(PARK + 10.0 * i, PARK, 0));
        }
        for (int i = 0; i < robots.size(); i++) {
            Pioneer p = robots.get(i);
            RobotSpec spec = scene.robots().get(i);
            if (p != attentive && spec.pose().isPresent()) {
                place(p, spec.pose().get());
            }
        }
    }

    private void placeOthers(SplittableRandom rng) {
        for (int i = 0; i < robots.size(); i++) {
            Pioneer p = robots.get(i);
            if (p != attentive && scene.robots().get(i).pose().isEmpty()) {
                drawStart(p, rng);
            }
        }
    }

    private void endReset(SplittableRandom rng) {
        noise = rng.split();
        // split only when used, so scenes without touch sources keep their streams
        if (stimuli.drawsRandomNumbers()) {
            stimuli.reseed(rng.split());
        }
        stimuli.endCycle(world, 0, attentive);
        senseAll();
        checkSonarCollision();
    }

    /** Draws and applies a start pose for {@code p}; the other robots stay where they are. */
    private Pose drawStart(Pioneer p, SplittableRandom rng) {
        List<StartRegion> regions = scene.startRegions();
        if (regions.isEmpty()) {
            throw new IllegalArgumentException(scene.source() + ": no start regions to draw a pose for robot \""
                    + p.name() + "\"");
        }
        double total = 0;
        for (StartRegion r : regions) {
            total += r.area();
        }
        for (int attempt = 0; attempt < MAX_START_ATTEMPTS; attempt++) {
            double pick = rng.nextDouble() * total;
            StartRegion region = regions.get(regions.size() - 1);
            for (StartRegion r : regions) {
                if (pick < r.area()) {
                    region = r;
                    break;
                }
                pick -= r.area();
            }
            double x = region.minX() + rng.nextDouble() * (region.maxX() - region.minX());
            double y = region.minY() + rng.nextDouble() * (region.maxY() - region.minY());
            double yaw = -Math.PI + rng.nextDouble() * 2 * Math.PI;
            Pose pose = new Pose(x, y, yaw);
            place(p, pose);
            if (!overlapsAnything(p) && nearestLaserHit(p) >= START_CLEARANCE) {
                LOG.debug("start pose for {} after {} draws: {}", p.name(), attempt + 1, pose);
                // The body stores its heading as cos/sin: report the pose it actually has.
                return p.pose();
            }
        }
        throw new IllegalArgumentException(scene.source() + ": $.startRegions: no collision-free start pose for robot \"" + p.name()
                + "\" in " + MAX_START_ATTEMPTS + " draws");
    }

    private double nearestLaserHit(Pioneer p) {
        sensing.sense(p, null, scratchLaser);
        double m = Double.POSITIVE_INFINITY;
        for (double v : scratchLaser) {
            m = Math.min(m, v);
        }
        return m;
    }

    /**
     * Moves a robot by hand (stopped, wheels unchanged) and refreshes dyn4j's broad phase, which
     * would otherwise keep the old position until the next step. Sensors are not re-read.
     */
    public void place(Pioneer p, Pose pose) {
        Body b = p.body;
        b.setTransform(SceneShapes.transform(pose));
        b.setLinearVelocity(0.0, 0.0);
        b.setAngularVelocity(0.0);
        b.clearForce();
        b.clearTorque();
        if (world.containsBody(b)) {
            world.getBroadphaseDetector().update(b);
            world.setUpdateRequired(true);
        }
    }

    /** @return true if the robot's body overlaps or touches any other body */
    public boolean overlapsAnything(Pioneer p) {
        return overlapping(p) != null;
    }

    /** Checks the solid shapes, so a robot inside a box (whose fixtures are its outline) counts too. */
    private String overlapping(Pioneer p) {
        Convex shape = p.body.getFixture(0).getShape();
        Transform t = p.body.getTransform();
        Transform identity = new Transform();
        for (int i = 0; i < solids.size(); i++) {
            if (SceneShapes.overlap(shape, t, solids.get(i), identity)) {
                return solidLabels.get(i);
            }
        }
        for (Pioneer other : robots) {
            if (other != p && SceneShapes.overlap(shape, t, other.body.getFixture(0).getShape(),
                    other.body.getTransform())) {
                return labels.get(other.body.getFixture(0));
            }
        }
        return null;
    }

    /**
     * Advances one cognitive cycle: Braitenberg robots choose their wheel speeds from their last
     * sonar readings, then {@code subSteps} physics steps run with every robot's velocity set from
     * its wheels before each, then all robots sense.
     */
    public void step() {
        for (Pioneer p : robots) {
            if (p.role() == RobotRole.BRAITENBERG) {
                braitenberg.wheels(p.sonar, wheels);
                p.setWheels(wheels[0], wheels[1]);
            }
        }
        stimuli.beginCycle();
        for (int k = 0; k < settings.subSteps(); k++) {
            for (Pioneer p : robots) {
                p.applyDrive();
            }
            // exact sub-step times (not integer division, which truncates when subSteps does not divide the period)
            double endMs = timeMs + (double) (k + 1) * settings.cyclePeriodMs() / settings.subSteps();
            stimuli.beforeSubStep(world, timeMs + (double) k * settings.cyclePeriodMs() / settings.subSteps(), attentive);
            world.step(1);
            stimuli.afterSubStep(world, endMs, attentive);
            for (Pioneer p : robots) {
                String other = touching(p);
                if (other != null) {
                    touched.put(p, true);
                    if (p == attentive && !collided) {
                        collided = true;
                        collisionCause = "body touched " + other + " at t=" + (endMs == Math.rint(endMs)
                                ? Long.toString((long) endMs) : Double.toString(endMs)) + " ms";
                    }
                }
            }
        }
        timeMs += settings.cyclePeriodMs();
        stimuli.endCycle(world, timeMs, attentive);
        senseAll();
        checkSonarCollision();
    }

    /** @return a label of a body the robot is in contact with after the last physics step, or null */
    private String touching(Pioneer p) {
        for (ContactConstraint<Body> c : world.getContacts(p.body)) {
            if (c.isEnabled() && !c.isSensor() && !c.getContacts().isEmpty()
                    && !StimulusField.isToucher(c.getOtherFixture(p.body), c.getOtherBody(p.body))) {
                String mover = StimulusField.label(c.getOtherBody(p.body));
                return mover != null ? mover : labels.getOrDefault(c.getOtherFixture(p.body), "a body");
            }
        }
        return null;
    }

    private void checkSonarCollision() {
        if (collided) {
            return;
        }
        for (int i = 0; i < attentive.sonar.length; i++) {
            if (attentive.sonar[i] < model.collisionSonarRange()) {
                collided = true;
                collisionCause = "sonar " + i + " read " + attentive.sonar[i] + " m < " + model.collisionSonarRange()
                        + " m at t=" + timeMs + " ms";
                return;
            }
        }
    }

    /** Re-reads every robot's sensors (the attentive robot's sonar and laser, the others' sonar). */
    public void senseAll() {
        for (Pioneer p : robots) {
            sensing.sense(p, p.sonar, p == attentive ? p.laser : null);
        }
        applyNoise();
    }

    private void applyNoise() {
        double sn = settings.sonarNoiseStd();
        double ln = settings.laserNoiseStd();
        for (int i = 0; i < noisySonar.length; i++) {
            double v = attentive.sonar[i];
            noisySonar[i] = sn > 0 ? clamp(v + sn * noise.nextGaussian(), model.sonarRange()) : v;
        }
        for (int i = 0; i < noisyLaser.length; i++) {
            double v = attentive.laser[i];
            noisyLaser[i] = ln > 0 ? clamp(v + ln * noise.nextGaussian(), model.laserRange()) : v;
        }
    }

    private static double clamp(double v, double range) {
        return Math.max(0.0, Math.min(range, v));
    }

    /** @return the attentive robot's sonar readings as its sensors report them (noise included), m */
    public double[] sonarReadings() {
        return noisySonar.clone();
    }

    /** @return the attentive robot's laser readings as its sensors report them (noise included), m */
    public double[] laserReadings() {
        return noisyLaser.clone();
    }

    /** @return the attentive robot's bumper ring at the end of the last cycle (see {@link BumperRing}) */
    public io.github.conaim.robot.BumperReading bumperReading() {
        return stimuli.bumper();
    }

    /** @return the attentive robot's {left, right} microphone intensities at the end of the last cycle */
    public double[] microphoneReadings() {
        return stimuli.hearing();
    }

    /** @return the bumper ring's geometry */
    public BumperRing bumperRing() {
        return bumperRing;
    }

    /** @return the microphones' geometry and sound model */
    public MicrophonePair microphones() {
        return microphones;
    }

    /** @return the touches and beep onsets the attentive robot met since the last reset, in order */
    public List<StimulusEvent> stimulusEvents() {
        return stimuli.events();
    }

    /** @return the centre {x, y} of every moving object of the scene, in scene order */
    public List<double[]> moverPositions() {
        return stimuli.moverPositions();
    }

    /** @return true once the attentive robot has collided since the last reset */
    public boolean isCollided() {
        return collided;
    }

    /** @return what the collision was ("body touched wall $.walls[0] at t=..."), or "" if none */
    public String collisionCause() {
        return collisionCause;
    }

    /** @return true if {@code p}'s body has touched another body since the last reset */
    public boolean hasTouched(Pioneer p) {
        return touched.getOrDefault(p, false);
    }

    /** @return simulated time since the last reset, ms */
    public long timeMs() {
        return timeMs;
    }

    /** @return the scene */
    public Scene scene() {
        return scene;
    }

    /** @return the robot model */
    public PioneerModel model() {
        return model;
    }

    /** @return the attentive robot */
    public Pioneer attentive() {
        return attentive;
    }

    /** @return all robots, in scene order */
    public List<Pioneer> robots() {
        return Collections.unmodifiableList(robots);
    }

    /** @return the sensing path that feeds the readings */
    public RangeSensing sensing() {
        return sensing;
    }

    /** @return dyn4j's {@code raycastClosest}, one ray at a time: the reference the cached path must equal */
    public RangeSensing referenceSensing() {
        return reference;
    }

    /** @return the sensing mode */
    public SensingMode mode() {
        return mode;
    }

    /** @return the current dyn4j world (replaced at every reset; do not add or remove bodies) */
    public World<Body> dyn4j() {
        return world;
    }

    /** @return the label of a fixture ("wall $.walls[0]", "obstacle $.obstacles[2] \"red box\"", "robot \"x\"") */
    public String label(BodyFixture f) {
        return labels.getOrDefault(f, "unknown fixture");
    }
}
