package io.github.conaim.behavior;

/**
 * The P controller of the rotate behaviours (thesis §7.4 and Appendix A, SPEC §6): for the
 * heading error e = wrap(target − yaw) in (−π, π], the body's angular speed is
 * {@code ω = clamp(Kp·e, −ωmax, ωmax)}, and 0 once {@code |e| ≤ tolerance}; a differential drive
 * turns ω into wheel speeds {@code (−ω·(track/2)/r, +ω·(track/2)/r)}, so positive ω (counter-clockwise,
 * to the left) runs the left wheel backwards and the right one forwards.
 *
 * <p>Immutable; defaults Kp = 8, ωmax = 2 rad/s, tolerance 0.0349066 rad (2°), Pioneer P3-DX
 * track 0.331 m and wheel radius 0.0975 m.
 */
public final class HeadingController {

    /** Appendix A: the gain without overshoot. */
    public static final double DEFAULT_KP = 8.0;
    /** SPEC §6: largest body angular speed, rad/s. */
    public static final double DEFAULT_MAX_ANGULAR_SPEED = 2.0;
    /** Thesis §7.4: the heading error at which the rotation stops, rad. */
    public static final double DEFAULT_TOLERANCE = 0.0349066;
    /** SPEC §3: Pioneer P3-DX wheel track, m. */
    public static final double DEFAULT_TRACK = 0.331;
    /** SPEC §3: Pioneer P3-DX wheel radius, m. */
    public static final double DEFAULT_WHEEL_RADIUS = 0.0975;

    private static final double TWO_PI = 2.0 * Math.PI;

    private final double kp;
    private final double maxAngularSpeed;
    private final double tolerance;
    private final double track;
    private final double wheelRadius;

    /** The thesis controller. */
    public HeadingController() {
        this(DEFAULT_KP, DEFAULT_MAX_ANGULAR_SPEED, DEFAULT_TOLERANCE, DEFAULT_TRACK, DEFAULT_WHEEL_RADIUS);
    }

    /**
     * @param kp              proportional gain, positive
     * @param maxAngularSpeed largest |ω|, rad/s, positive
     * @param tolerance       |e| at or below which ω = 0, rad, non-negative
     * @param track           distance between the wheels, m, positive
     * @param wheelRadius     wheel radius, m, positive
     */
    public HeadingController(double kp, double maxAngularSpeed, double tolerance, double track, double wheelRadius) {
        this.kp = positive(kp, "kp");
        this.maxAngularSpeed = positive(maxAngularSpeed, "maxAngularSpeed");
        if (!(tolerance >= 0.0) || !Double.isFinite(tolerance)) {
            throw new IllegalArgumentException("tolerance must be non-negative and finite, got " + tolerance);
        }
        this.tolerance = tolerance;
        this.track = positive(track, "track");
        this.wheelRadius = positive(wheelRadius, "wheelRadius");
    }

    /**
     * @param angle an angle, rad, finite
     * @return the same direction in (−π, π]
     */
    public static double wrap(double angle) {
        double r = Math.IEEEremainder(angle, TWO_PI); // in [−π, π]
        return r <= -Math.PI ? r + TWO_PI : r;
    }

    /**
     * @param error the heading error, rad (wrapped or not)
     * @return ω, rad/s: 0 within the tolerance, otherwise Kp·e clamped to ±ωmax
     */
    public double angularSpeed(double error) {
        double e = wrap(error);
        if (Math.abs(e) <= tolerance) {
            return 0.0;
        }
        return Math.max(-maxAngularSpeed, Math.min(maxAngularSpeed, kp * e));
    }

    /**
     * @param targetYaw the heading to reach, rad
     * @param yaw       the current heading, rad
     * @return the wheel command turning in place towards the target
     */
    public WheelCommand command(double targetYaw, double yaw) {
        return wheelsFor(angularSpeed(targetYaw - yaw));
    }

    /**
     * @param omega the body's angular speed, rad/s, counter-clockwise positive
     * @return the wheel speeds that turn in place at that rate
     */
    public WheelCommand wheelsFor(double omega) {
        if (omega == 0.0) {
            return WheelCommand.STOP;
        }
        double wheel = omega * (track / 2.0) / wheelRadius;
        return new WheelCommand(-wheel, wheel);
    }

    /** @return Kp */
    public double getKp() {
        return kp;
    }

    /** @return ωmax, rad/s */
    public double getMaxAngularSpeed() {
        return maxAngularSpeed;
    }

    /** @return the stop tolerance, rad */
    public double getTolerance() {
        return tolerance;
    }

    private static double positive(double v, String name) {
        if (!(v > 0.0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " must be positive and finite, got " + v);
        }
        return v;
    }
}
