package io.github.conaim.sim.scene;

/**
 * A moving object of a scene (Table 5.1): a disc that follows a scripted kinematic
 * {@link Path}, seen by sonar and laser, colliding with robots but not with the scenery.
 *
 * @param name   name (may be empty)
 * @param radius disc radius, m, &gt; 0
 * @param path   where it is at every simulated time
 * @param rgb    colour, 0xRRGGBB
 */
public record MovingObject(String name, double radius, Path path, int rgb) {

    /** A closed-form trajectory: position and velocity at simulated time t (s since reset). */
    public sealed interface Path permits Orbit, Line {

        /** @return {x, y} at time {@code t} seconds */
        double[] position(double t);

        /** @return {vx, vy} at time {@code t} seconds, m/s */
        double[] velocity(double t);
    }

    /**
     * A circle around {@code (cx, cy)} at constant angular speed: angle(t) = startAngle + ω t.
     *
     * @param cx           centre x, m
     * @param cy           centre y, m
     * @param radius       radius, m, &gt; 0
     * @param startAngle   angle at t = 0, rad, counter-clockwise from +x
     * @param angularSpeed ω, rad/s (negative: clockwise; 0: fixed)
     */
    public record Orbit(double cx, double cy, double radius, double startAngle, double angularSpeed) implements Path {
        @Override
        public double[] position(double t) {
            double a = startAngle + angularSpeed * t;
            return new double[] {cx + radius * Math.cos(a), cy + radius * Math.sin(a)};
        }

        @Override
        public double[] velocity(double t) {
            double a = startAngle + angularSpeed * t;
            return new double[] {-radius * angularSpeed * Math.sin(a), radius * angularSpeed * Math.cos(a)};
        }
    }

    /**
     * Back and forth along the segment from {@code (x1, y1)} to {@code (x2, y2)} at constant speed,
     * starting at the first end at t = 0.
     *
     * @param x1    first end x, m
     * @param y1    first end y, m
     * @param x2    second end x, m
     * @param y2    second end y, m
     * @param speed m/s, ≥ 0
     */
    public record Line(double x1, double y1, double x2, double y2, double speed) implements Path {
        private double length() {
            return Math.hypot(x2 - x1, y2 - y1);
        }

        /** @return the fraction of the way from the first end, in [0, 1], and the direction (+1 or −1) */
        private double[] phase(double t) {
            double len = length();
            double s = speed * t;
            double period = 2 * len;
            double m = s % period;
            return m <= len ? new double[] {m / len, 1} : new double[] {(period - m) / len, -1};
        }

        @Override
        public double[] position(double t) {
            double f = phase(t)[0];
            return new double[] {x1 + f * (x2 - x1), y1 + f * (y2 - y1)};
        }

        @Override
        public double[] velocity(double t) {
            double dir = phase(t)[1];
            double len = length();
            return new double[] {dir * speed * (x2 - x1) / len, dir * speed * (y2 - y1) / len};
        }
    }
}
