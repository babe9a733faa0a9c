package io.github.conaim.robot;

/**
 * A planar pose in the world frame: metres and radians, counter-clockwise positive, yaw 0 along +x.
 *
 * @param x   position along the world x axis, m
 * @param y   position along the world y axis, m
 * @param yaw heading, rad
 */
public record Pose(double x, double y, double yaw) {

    /** @throws IllegalArgumentException if a component is NaN or infinite */
    public Pose {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(yaw)) {
            throw new IllegalArgumentException("pose components must be finite, got (" + x + ", " + y + ", " + yaw + ")");
        }
    }

    /** @return {@code [x, y, yaw]} */
    public double[] toArray() {
        return new double[] {x, y, yaw};
    }
}
