package io.github.conaim.sim;

import io.github.conaim.robot.SonarHeadings;

/**
 * Geometry and limits of a simulated Pioneer P3-DX (SPEC §3): body, wheels, the 8 front sonars and
 * the 180-ray laser. Every value is a parameter; {@link #P3DX} holds the SPEC defaults.
 *
 * <p>Frames: robot x axis forward, y axis to the left, angles counter-clockwise positive. The body
 * rectangle and the laser are centred on the axle midpoint, which is also the body origin.
 *
 * @param bodyLength          body extent along x, m
 * @param bodyWidth           body extent along y, m
 * @param wheelRadius         wheel radius, m
 * @param track               distance between the wheels, m
 * @param maxWheelSpeed       wheel angular speed limit, rad/s (commands are clamped to ±this)
 * @param sonarX              sonar mount x per sonar, index 0 leftmost, m
 * @param sonarY              sonar mount y per sonar, m
 * @param sonarHeadingDeg     sonar axis heading per sonar, degrees
 * @param sonarRange          sonar range; no hit reads this value, m
 * @param sonarConeDeg        full opening of a sonar cone, degrees
 * @param sonarRaysPerCone    rays per cone, spread evenly over the cone, edges included
 * @param laserRays           number of laser rays; ray i at heading 90° − (i + 0.5)·180°/laserRays
 * @param laserRange          laser range; no hit reads this value, m
 * @param collisionSonarRange a front sonar reading below this is a collision (SPEC §3), m
 */
public record PioneerModel(
        double bodyLength,
        double bodyWidth,
        double wheelRadius,
        double track,
        double maxWheelSpeed,
        double[] sonarX,
        double[] sonarY,
        double[] sonarHeadingDeg,
        double sonarRange,
        double sonarConeDeg,
        int sonarRaysPerCone,
        int laserRays,
        double laserRange,
        double collisionSonarRange) {

    /** The SPEC §3 Pioneer P3-DX. */
    public static final PioneerModel P3DX = new PioneerModel(
            0.455, 0.381, 0.0975, 0.331, 12.0,
            new double[] {0.1067, 0.1557, 0.1909, 0.2095, 0.2095, 0.1909, 0.1558, 0.1067},
            new double[] {0.1382, 0.1250, 0.0831, 0.0273, -0.0273, -0.0785, -0.1203, -0.1382},
            SonarHeadings.degrees(),
            1.0, 30.0, 5, 180, 10.0, 0.07);

    /** Validates the parameters and keeps private copies of the arrays. */
    public PioneerModel {
        positive("bodyLength", bodyLength);
        positive("bodyWidth", bodyWidth);
        positive("wheelRadius", wheelRadius);
        positive("track", track);
        positive("maxWheelSpeed", maxWheelSpeed);
        positive("sonarRange", sonarRange);
        positive("laserRange", laserRange);
        if (!(collisionSonarRange >= 0) || !Double.isFinite(collisionSonarRange)) {
            throw new IllegalArgumentException("collisionSonarRange must be >= 0, got " + collisionSonarRange);
        }
        if (!(sonarConeDeg >= 0 && sonarConeDeg < 180)) {
            throw new IllegalArgumentException("sonarConeDeg must be in [0, 180), got " + sonarConeDeg);
        }
        if (sonarRaysPerCone < 1 || laserRays < 1) {
            throw new IllegalArgumentException("sonarRaysPerCone and laserRays must be >= 1");
        }
        if (sonarX.length != sonarY.length || sonarX.length != sonarHeadingDeg.length || sonarX.length == 0) {
            throw new IllegalArgumentException("sonarX, sonarY and sonarHeadingDeg must have the same non-zero length");
        }
        sonarX = sonarX.clone();
        sonarY = sonarY.clone();
        sonarHeadingDeg = sonarHeadingDeg.clone();
    }

    private static void positive(String name, double v) {
        if (!(v > 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " must be positive and finite, got " + v);
        }
    }

    /** @return the number of sonars */
    public int sonarCount() {
        return sonarX.length;
    }

    /** @return a copy of the sonar mount x coordinates */
    @Override
    public double[] sonarX() {
        return sonarX.clone();
    }

    /** @return a copy of the sonar mount y coordinates */
    @Override
    public double[] sonarY() {
        return sonarY.clone();
    }

    /** @return a copy of the sonar headings in degrees */
    @Override
    public double[] sonarHeadingDeg() {
        return sonarHeadingDeg.clone();
    }

    /** @return sonar {@code i}'s axis heading in the robot frame, radians */
    public double sonarHeading(int i) {
        return Math.toRadians(sonarHeadingDeg[i]);
    }

    /** @return laser ray {@code i}'s heading in the robot frame, radians (index 0 leftmost) */
    public double laserHeading(int i) {
        return Math.toRadians(90.0 - (i + 0.5) * 180.0 / laserRays);
    }

    /**
     * @return ray {@code k}'s offset from its sonar's axis, radians: the rays spread evenly over the
     *         cone with the first and last on its edges (one ray lies on the axis)
     */
    public double sonarRayOffset(int k) {
        if (sonarRaysPerCone == 1) {
            return 0.0;
        }
        double half = Math.toRadians(sonarConeDeg) / 2.0;
        return -half + k * (2.0 * half / (sonarRaysPerCone - 1));
    }

    /** @return forward speed of the axle midpoint for the given wheel speeds, m/s */
    public double linearSpeed(double left, double right) {
        return wheelRadius * (left + right) / 2.0;
    }

    /** @return turning rate for the given wheel speeds, rad/s, counter-clockwise positive */
    public double angularSpeed(double left, double right) {
        return wheelRadius * (right - left) / track;
    }

    /** @return {@code speed} clamped to ±{@link #maxWheelSpeed}; NaN becomes 0 */
    public double clampWheel(double speed) {
        if (Double.isNaN(speed)) {
            return 0.0;
        }
        return Math.max(-maxWheelSpeed, Math.min(maxWheelSpeed, speed));
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof PioneerModel m)) {
            return false;
        }
        return bodyLength == m.bodyLength && bodyWidth == m.bodyWidth && wheelRadius == m.wheelRadius
                && track == m.track && maxWheelSpeed == m.maxWheelSpeed
                && java.util.Arrays.equals(sonarX, m.sonarX) && java.util.Arrays.equals(sonarY, m.sonarY)
                && java.util.Arrays.equals(sonarHeadingDeg, m.sonarHeadingDeg) && sonarRange == m.sonarRange
                && sonarConeDeg == m.sonarConeDeg && sonarRaysPerCone == m.sonarRaysPerCone
                && laserRays == m.laserRays && laserRange == m.laserRange
                && collisionSonarRange == m.collisionSonarRange;
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(bodyLength, bodyWidth, wheelRadius, track, maxWheelSpeed,
                java.util.Arrays.hashCode(sonarX), java.util.Arrays.hashCode(sonarY),
                java.util.Arrays.hashCode(sonarHeadingDeg), sonarRange, sonarConeDeg, sonarRaysPerCone,
                laserRays, laserRange, collisionSonarRange);
    }

    @Override
    public String toString() {
        return "PioneerModel[body " + bodyLength + "x" + bodyWidth + " m, wheels r=" + wheelRadius
                + " track=" + track + ", " + sonarCount() + " sonars x " + sonarRaysPerCone + " rays, "
                + laserRays + " laser rays]";
    }
}
