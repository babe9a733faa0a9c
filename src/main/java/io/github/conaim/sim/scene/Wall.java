package io.github.conaim.sim.scene;

/**
 * A wall: a line segment from (x1, y1) to (x2, y2), a dyn4j {@code Segment} fixture on a static body.
 *
 * @param x1  first end x, m
 * @param y1  first end y, m
 * @param x2  second end x, m
 * @param y2  second end y, m
 * @param rgb colour, 0xRRGGBB
 */
public record Wall(double x1, double y1, double x2, double y2, int rgb) {

    /** @return the wall's length, m */
    public double length() {
        return Math.hypot(x2 - x1, y2 - y1);
    }
}
