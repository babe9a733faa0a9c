package io.github.conaim.sim;

import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Bumpers;
import io.github.conaim.robot.Microphones;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.Sensors;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.WorldView;
import io.github.conaim.sim.scene.Scene;
import java.awt.image.BufferedImage;
import java.util.OptionalInt;

/**
 * The dyn4j world as the mind's {@code OutsideCommunication} (thesis §6.5): the attentive Pioneer's
 * 8 sonars, 180-ray laser, ground truth and wheels, plus the simulation side (reset, step,
 * collision). Readings are the ones sensed at the end of the last {@link #step()} or reset, so
 * reading a sensor twice within a cycle gives the same values (and never draws new noise).
 * It also has the simulated bumper ring and microphone pair ({@link Bumpers}, {@link Microphones}),
 * and draws itself ({@link WorldView}: {@link WorldRenderer} with the sensors overlaid, a
 * {@value #VIEW_WIDTH} px wide picture).
 */
public final class SimOutsideCommunication implements OutsideCommunication, SimulatedBody, Bumpers, Microphones,
        WorldView {

    /** The width in pixels of the pictures {@link #drawView} draws; the height follows the scene. */
    public static final int VIEW_WIDTH = 640;

    private final PioneerWorld world;
    private final Sensor<double[]> sonar;
    private final Sensor<double[]> laser;
    private final Sensor<Pose> groundTruth;
    private final Sensor<BumperReading> bumper;
    private final Sensor<double[]> microphones;
    private final Motor left;
    private final Motor right;
    private WorldRenderer renderer;

    /** @param world the world whose attentive robot this door opens onto */
    public SimOutsideCommunication(PioneerWorld world) {
        this.world = world;
        this.sonar = Sensors.of("sonar", world::sonarReadings);
        this.laser = Sensors.of("laser", world::laserReadings);
        this.groundTruth = Sensors.of("groundTruth", () -> world.attentive().pose());
        this.bumper = Sensors.of("bumper", world::bumperReading);
        this.microphones = Sensors.of("microphones", world::microphoneReadings);
        this.left = new Wheel("leftWheel", true);
        this.right = new Wheel("rightWheel", false);
    }

    /** @return a door onto a new world of {@code scene} (SPEC robot, cached sensing, seed 0) */
    public static SimOutsideCommunication of(Scene scene) {
        return new SimOutsideCommunication(new PioneerWorld(scene));
    }

    /** @return the world behind this door */
    public PioneerWorld world() {
        return world;
    }

    @Override
    public Sensor<double[]> getSonar() {
        return sonar;
    }

    @Override
    public Sensor<double[]> getLaser() {
        return laser;
    }

    @Override
    public Sensor<Pose> getGroundTruth() {
        return groundTruth;
    }

    @Override
    public Sensor<BumperReading> getBumper() {
        return bumper;
    }

    @Override
    public Sensor<double[]> getMicrophones() {
        return microphones;
    }

    @Override
    public int getBumperSegments() {
        return world.bumperRing().segments();
    }

    @Override
    public double getBumperSegmentBearing(int k) {
        return world.bumperRing().centreBearing(k);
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
    public double getSonarRange() {
        return world.model().sonarRange();
    }

    @Override
    public double getLaserRange() {
        return world.model().laserRange();
    }

    @Override
    public void reset(Pose start, long seed) {
        java.util.Objects.requireNonNull(start, "start");
        world.reset(start, seed);
    }

    /**
     * Resets to a random collision-free start pose drawn with {@code seed} (SPEC §6 episodes).
     *
     * @return the start pose
     */
    @Override
    public Pose resetRandom(long seed) {
        return world.resetRandom(seed);
    }

    @Override
    public boolean isCollided() {
        return world.isCollided();
    }

    @Override
    public boolean step() {
        world.step();
        return true;
    }

    /** @return the world's step, its scene's {@code cyclePeriodMs} */
    @Override
    public OptionalInt cyclePeriodMs() {
        return OptionalInt.of(world.scene().world().cyclePeriodMs());
    }

    @Override
    public long getTimeMs() {
        return world.timeMs();
    }

    @Override
    public int viewWidth() {
        return renderer().width();
    }

    @Override
    public int viewHeight() {
        return renderer().height();
    }

    /**
     * The world drawn by {@link WorldRenderer}: the attentive robot's laser rays and every robot's
     * sonar cones, the winner's direction and the salience bar strip; the default caption is the
     * scene's name, the simulated time and whether the robot collided.
     */
    @Override
    public BufferedImage drawView(int winner, double[] salience, String caption) {
        Overlay overlay = Overlay.SENSORS.withWinner(winner).withSalience(salience).withCaption(caption);
        return renderer().render(world, overlay);
    }

    private WorldRenderer renderer() {
        if (renderer == null) {
            renderer = new WorldRenderer(world.scene(), VIEW_WIDTH);
        }
        return renderer;
    }

    private final class Wheel implements Motor {
        private final String name;
        private final boolean isLeft;

        Wheel(String name, boolean isLeft) {
            this.name = name;
            this.isLeft = isLeft;
        }

        @Override
        public void setSpeed(double speed) {
            Pioneer p = world.attentive();
            if (isLeft) {
                p.setWheels(speed, p.rightWheel());
            } else {
                p.setWheels(p.leftWheel(), speed);
            }
        }

        @Override
        public double getSpeed() {
            Pioneer p = world.attentive();
            return isLeft ? p.leftWheel() : p.rightWheel();
        }

        @Override
        public String getName() {
            return name;
        }
    }
}
