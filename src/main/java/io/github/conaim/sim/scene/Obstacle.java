package io.github.conaim.sim.scene;

/** A static obstacle of a scene: a box, a cylinder or a convex polygon, with a colour. */
public sealed interface Obstacle permits Obstacle.Box, Obstacle.Cylinder, Obstacle.Polygon {

    /** @return the obstacle's name (may be empty) */
    String name();

    /** @return colour, 0xRRGGBB */
    int rgb();

    /** @return x of the obstacle's reference point, m */
    double x();

    /** @return y of the obstacle's reference point, m */
    double y();

    /**
     * A rectangle centred on (x, y), rotated by yaw.
     *
     * @param name   name
     * @param x      centre x, m
     * @param y      centre y, m
     * @param yaw    rotation, rad
     * @param width  extent along its own x axis, m
     * @param height extent along its own y axis, m
     * @param rgb    colour
     */
    record Box(String name, double x, double y, double yaw, double width, double height, int rgb) implements Obstacle {
    }

    /**
     * A circle (a cylinder seen from above).
     *
     * @param name   name
     * @param x      centre x, m
     * @param y      centre y, m
     * @param radius radius, m
     * @param rgb    colour
     */
    record Cylinder(String name, double x, double y, double radius, int rgb) implements Obstacle {
    }

    /**
     * A convex polygon given in its own frame, placed at (x, y) and rotated by yaw.
     *
     * @param name     name
     * @param x        placement x, m
     * @param y        placement y, m
     * @param yaw      rotation, rad
     * @param vertices local vertices, counter-clockwise, {@code [[x, y], ...]}
     * @param rgb      colour
     */
    record Polygon(String name, double x, double y, double yaw, double[][] vertices, int rgb) implements Obstacle {

        /** Keeps a deep copy of the vertices. */
        public Polygon {
            vertices = copy(vertices);
        }

        /** @return a deep copy of the vertices */
        @Override
        public double[][] vertices() {
            return copy(vertices);
        }

        private static double[][] copy(double[][] v) {
            double[][] c = new double[v.length][];
            for (int i = 0; i < v.length; i++) {
                c[i] = v[i].clone();
            }
            return c;
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof Polygon p && name.equals(p.name) && x == p.x && y == p.y && yaw == p.yaw
                    && rgb == p.rgb && java.util.Arrays.deepEquals(vertices, p.vertices);
        }

        @Override
        public int hashCode() {
            return java.util.Objects.hash(name, x, y, yaw, rgb, java.util.Arrays.deepHashCode(vertices));
        }

        @Override
        public String toString() {
            return "Polygon[" + name + " at (" + x + ", " + y + ", " + yaw + "), "
                    + java.util.Arrays.deepToString(vertices) + "]";
        }
    }
}
