package io.github.conaim.sim;

/**
 * The geometry of the simulated bumper ring: {@code N} contact segments around the
 * robot's body, split by bearing from the body's centre (the axle midpoint). Segment k covers the
 * bearings {@code (β_k − π/N, β_k + π/N]} around its centre {@code β_k = π − (k + ½)·2π/N}, so
 * index 0 is the rear-left segment and the indices run clockwise, as the sonars do (index 0
 * leftmost). With the default N = 8: centres 157.5°, 112.5°, 67.5°, 22.5°, −22.5°, −67.5°,
 * −112.5°, −157.5°; the two front segments (3 and 4) meet on the heading (which is segment 4's), and
 * a flat wall ahead or behind touches the body at two corners, bearings ±39.9° (segments 3, 4) or
 * ±140.1° (segments 0, 7).
 *
 * <p>A contact point reported by dyn4j, in world coordinates, is turned into its bearing in the
 * robot frame and counted on the segment that covers it.
 */
public final class BumperRing {

    /** Default number of segments. */
    public static final int DEFAULT_SEGMENTS = 8;

    private final int segments;

    /** @param segments the number of segments, at least 1 */
    public BumperRing(int segments) {
        if (segments < 1) {
            throw new IllegalArgumentException("a bumper ring needs at least one segment, got " + segments);
        }
        this.segments = segments;
    }

    /** @return the number of segments */
    public int segments() {
        return segments;
    }

    /** @return segment {@code k}'s centre bearing, rad, in (−π, π) */
    public double centreBearing(int k) {
        if (k < 0 || k >= segments) {
            throw new IndexOutOfBoundsException("bumper segment " + k + " outside [0, " + segments + ")");
        }
        return Math.PI - (k + 0.5) * 2 * Math.PI / segments;
    }

    /**
     * @param bearing a bearing in the robot frame, rad (any value; it is wrapped)
     * @return the segment that covers it
     */
    public int segmentOf(double bearing) {
        double w = Math.IEEEremainder(bearing, 2 * Math.PI); // [−π, π]
        int k = (int) Math.floor((Math.PI - w) / (2 * Math.PI / segments));
        return Math.max(0, Math.min(segments - 1, k));
    }

    /**
     * @param px    contact point x, world, m
     * @param py    contact point y, world, m
     * @param x     robot centre x, m
     * @param y     robot centre y, m
     * @param yaw   robot heading, rad
     * @return the segment the contact point lies on
     */
    public int segmentOf(double px, double py, double x, double y, double yaw) {
        return segmentOf(Math.atan2(py - y, px - x) - yaw);
    }
}
