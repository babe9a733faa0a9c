package io.github.conaim.sim;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.RobotRole;
import org.dyn4j.dynamics.Body;
import org.dyn4j.dynamics.BodyFixture;
import org.dyn4j.geometry.Geometry;
import org.dyn4j.geometry.MassType;
import org.dyn4j.geometry.Transform;

/**
 * One Pioneer P3-DX in a {@link PioneerWorld}: a dynamic dyn4j body driven as a differential drive,
 * its commanded wheel speeds and its latest noise-free sonar and laser readings.
 *
 * <p>The wheels are not bodies: every physics sub-step sets the body's velocity from the wheel
 * speeds ({@code v = r(ωL + ωR)/2}, {@code ω = r(ωR − ωL)/track}) and lets the contact solver stop
 * it at walls. A kinematic body would pass through walls, hence the dynamic body.
 */
public final class Pioneer {

    /** Friction of the robot's body against other bodies; low, so a robot slides along walls. */
    static final double BODY_FRICTION = 0.2;

    private final String name;
    private final RobotRole role;
    private final boolean fixed;
    private final int rgb;
    private final PioneerModel model;
    final Body body;
    final RayFan sonarFan;
    final RayFan laserFan;
    final double[] sonar;
    final double[] laser;
    private double left;
    private double right;

    Pioneer(String name, RobotRole role, boolean fixed, int rgb, PioneerModel model) {
        this.name = name;
        this.role = role;
        this.fixed = fixed;
        this.rgb = rgb;
        this.model = model;
        this.body = new Body();
        BodyFixture f = body.addFixture(Geometry.createRectangle(model.bodyLength(), model.bodyWidth()));
        f.setFriction(BODY_FRICTION);
        f.setRestitution(0.0);
        body.setMass(fixed ? MassType.INFINITE : MassType.NORMAL);
        // No damping: the commanded velocity is the velocity (the kinematics tests rely on it).
        body.setLinearDamping(0.0);
        body.setAngularDamping(0.0);
        // A body at rest ignores new velocities.
        body.setAtRestDetectionEnabled(false);
        body.setUserData(this);
        this.sonarFan = RayFan.sonar(model);
        this.laserFan = RayFan.laser(model);
        this.sonar = new double[model.sonarCount()];
        this.laser = new double[model.laserRays()];
        java.util.Arrays.fill(sonar, model.sonarRange());
        java.util.Arrays.fill(laser, model.laserRange());
    }

    /** @return the robot's name in its scene */
    public String name() {
        return name;
    }

    /** @return who drives this robot */
    public RobotRole role() {
        return role;
    }

    /** @return true if the robot is bolted to the floor: infinite mass, wheel commands ignored */
    public boolean fixed() {
        return fixed;
    }

    /** @return the body colour, 0xRRGGBB */
    public int rgb() {
        return rgb;
    }

    /** @return the robot's geometry and limits */
    public PioneerModel model() {
        return model;
    }

    /** @return the dyn4j body (read it; move robots through {@link PioneerWorld#place}) */
    public Body body() {
        return body;
    }

    /** @return the current pose, yaw in (−π, π] */
    public Pose pose() {
        Transform t = body.getTransform();
        return new Pose(t.getTranslationX(), t.getTranslationY(), t.getRotationAngle());
    }

    /** Commands the wheels; each speed is clamped to ±{@link PioneerModel#maxWheelSpeed()}. */
    public void setWheels(double leftSpeed, double rightSpeed) {
        if (Double.isNaN(leftSpeed) || Double.isNaN(rightSpeed)) {
            throw new IllegalArgumentException("a wheel speed is a number of rad/s, got NaN (" + (Double.isNaN(leftSpeed)
                    ? "left" : "right") + " wheel)");
        }
        this.left = model.clampWheel(leftSpeed);
        this.right = model.clampWheel(rightSpeed);
    }

    /** @return the commanded left wheel speed after clamping, rad/s */
    public double leftWheel() {
        return left;
    }

    /** @return the commanded right wheel speed after clamping, rad/s */
    public double rightWheel() {
        return right;
    }

    /** @return a copy of the latest noise-free sonar readings, m */
    public double[] sonar() {
        return sonar.clone();
    }

    /** @return a copy of the latest noise-free laser readings, m */
    public double[] laser() {
        return laser.clone();
    }

    /** @return the sonar fan as placed at the last sensing */
    public RayFan sonarFan() {
        return sonarFan;
    }

    /** @return the laser fan as placed at the last sensing */
    public RayFan laserFan() {
        return laserFan;
    }

    /** Sets the body velocity from the wheel speeds; called before every physics sub-step. */
    void applyDrive() {
        if (fixed) {
            return;
        }
        Transform t = body.getTransform();
        double v = model.linearSpeed(left, right);
        body.setLinearVelocity(v * t.getCost(), v * t.getSint());
        body.setAngularVelocity(model.angularSpeed(left, right));
    }

    /** Places both ray fans at the body's current pose. */
    void placeFans() {
        Transform t = body.getTransform();
        double x = t.getTranslationX();
        double y = t.getTranslationY();
        double c = t.getCost();
        double s = t.getSint();
        double yaw = Math.atan2(s, c);
        sonarFan.place(x, y, yaw, c, s);
        laserFan.place(x, y, yaw, c, s);
    }

    @Override
    public String toString() {
        return "Pioneer[" + name + ", " + role + (fixed ? ", fixed" : "") + ", " + pose() + "]";
    }
}
