package io.github.conaim.sim;

/**
 * The Braitenberg obstacle avoider of the V-REP Pioneer demo (SPEC §3), driving a second robot from
 * its own 8 front sonars: for a reading d below {@code noDetectionDist},
 * {@code detect = 1 − (max(d, maxDetectionDist) − maxDetectionDist)/(noDetectionDist − maxDetectionDist)},
 * else 0; {@code vLeft = v0 + Σ bL[i]·detect[i]}, {@code vRight = v0 + Σ bR[i]·detect[i]}.
 *
 * @param noDetectionDist  readings at or beyond this are ignored, m
 * @param maxDetectionDist readings at or below this count fully, m
 * @param v0               cruising wheel speed, rad/s
 * @param left             weights of each sonar on the left wheel
 * @param right            weights of each sonar on the right wheel
 */
public record BraitenbergController(double noDetectionDist, double maxDetectionDist, double v0,
        double[] left, double[] right) {

    /** The SPEC §3 parameters. */
    public static final BraitenbergController V_REP = new BraitenbergController(0.5, 0.2, 2.0,
            new double[] {-0.2, -0.4, -0.6, -0.8, -1.0, -1.2, -1.4, -1.6},
            new double[] {-1.6, -1.4, -1.2, -1.0, -0.8, -0.6, -0.4, -0.2});

    /** Validates the parameters and keeps private copies of the weights. */
    public BraitenbergController {
        if (!(noDetectionDist > maxDetectionDist) || !(maxDetectionDist >= 0)) {
            throw new IllegalArgumentException("need noDetectionDist > maxDetectionDist >= 0, got "
                    + noDetectionDist + ", " + maxDetectionDist);
        }
        if (left.length != right.length) {
            throw new IllegalArgumentException("left and right weights must have the same length");
        }
        left = left.clone();
        right = right.clone();
    }

    /** @return a copy of the left-wheel weights */
    @Override
    public double[] left() {
        return left.clone();
    }

    /** @return a copy of the right-wheel weights */
    @Override
    public double[] right() {
        return right.clone();
    }

    /** @return the detection strength in [0, 1] of one sonar reading {@code d} */
    public double detect(double d) {
        if (!(d < noDetectionDist)) {
            return 0.0;
        }
        return 1.0 - (Math.max(d, maxDetectionDist) - maxDetectionDist) / (noDetectionDist - maxDetectionDist);
    }

    /**
     * Computes the wheel speeds for one set of sonar readings.
     *
     * @param sonar the readings, m, one per weight
     * @param out   receives {vLeft, vRight}, rad/s
     */
    public void wheels(double[] sonar, double[] out) {
        if (sonar.length != left.length) {
            throw new IllegalArgumentException("expected " + left.length + " sonar readings, got " + sonar.length);
        }
        double vl = v0;
        double vr = v0;
        for (int i = 0; i < sonar.length; i++) {
            double det = detect(sonar[i]);
            vl += left[i] * det;
            vr += right[i] * det;
        }
        out[0] = vl;
        out[1] = vr;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof BraitenbergController b && noDetectionDist == b.noDetectionDist
                && maxDetectionDist == b.maxDetectionDist && v0 == b.v0
                && java.util.Arrays.equals(left, b.left) && java.util.Arrays.equals(right, b.right);
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(noDetectionDist, maxDetectionDist, v0,
                java.util.Arrays.hashCode(left), java.util.Arrays.hashCode(right));
    }

    @Override
    public String toString() {
        return "BraitenbergController[noDetection=" + noDetectionDist + ", maxDetection=" + maxDetectionDist
                + ", v0=" + v0 + "]";
    }
}
