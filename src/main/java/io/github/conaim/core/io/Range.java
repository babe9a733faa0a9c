package io.github.conaim.core.io;

/**
 * The valid range of one numeric input (a configuration field, a scene value, a world setting),
 * with its unit, so that every reader checks a value the same way and words the problem the same
 * way: {@code must be in [min, max] unit, got value}. Each reader puts its own source and path in
 * front ({@code file: $.walls[0].from[0]: ...} or {@code file: field 'tau' ...}).
 *
 * <p>The ranges of the physical and size fields are constants here, and documented in
 * {@code docs/reproduction-howto.md} (parameters) and {@code docs/scenes.md} (scenes).
 *
 * @param min          the smallest valid value
 * @param max          the largest valid value
 * @param minExclusive whether {@code min} itself is invalid (a size must be positive)
 * @param unit         the unit, shown after the range ({@code ""} for none)
 */
public record Range(double min, double max, boolean minExclusive, String unit) {

    /** Wheel speeds, rad/s: the Pioneer's wheels turn at most 12 rad/s either way. */
    public static final Range WHEEL_SPEED = closed(-12, 12, "rad/s");
    /** A reward per step. */
    public static final Range REWARD = closed(-1e6, 1e6, "");
    /** A cognitive cycle, simulated ms. */
    public static final Range CYCLE_PERIOD_MS = closed(1, 10_000, "ms");
    /** Physics sub-steps per cycle. */
    public static final Range SUB_STEPS = closed(1, 1000, "");
    /**
     * The length of one physics sub-step, ms (cycle period / sub-steps): at the wheels' 12 rad/s
     * the robot moves 0.12 m in 100 ms, under a third of its width, so it cannot pass through a wall.
     */
    public static final Range SUB_STEP_MS = closed(0.001, 100, "ms");
    /** A coordinate of a scene, m. */
    public static final Range COORDINATE = closed(-1e4, 1e4, "m");
    /** A size (length, radius, width) in a scene, m: 1 mm to 10 km. */
    public static final Range SIZE = closed(1e-3, 1e4, "m");
    /** An angle, rad or degrees (a heading, a start angle, a bearing). */
    public static final Range ANGLE = closed(-1e4, 1e4, "");
    /** The standard deviation of a sensor's noise, m. */
    public static final Range NOISE_STD = closed(0, 10, "m");
    /** A linear speed of a scene object, m/s. */
    public static final Range SPEED = closed(0, 100, "m/s");
    /** An angular speed of a scene object, rad/s. */
    public static final Range ANGULAR_SPEED = closed(-100, 100, "rad/s");
    /** A time in a schedule, ms (about 11.6 simulated days). */
    public static final Range SCHEDULE_MS = closed(0, 1e9, "ms");
    /** A sound level. */
    public static final Range LEVEL = new Range(0, 1e6, true, "");
    /** Discretisation levels τ: τ^8 states must stay a table that fits in memory. */
    public static final Range TAU = closed(2, 20, "");
    /** The level width λ of the discretiser. */
    public static final Range LAMBDA = new Range(0, 1e6, true, "");
    /** Training episodes (0 tests an untrained agent). */
    public static final Range EPISODES = closed(0, 1e7, "");
    /** Actions per episode, test runs, checkpoint and window sizes. */
    public static final Range COUNT = closed(1, 1e7, "");
    /** Greedy test runs. */
    public static final Range TEST_RUNS = closed(0, 1e6, "");

    /** @return the range [min, max] */
    public static Range closed(double min, double max, String unit) {
        return new Range(min, max, false, unit);
    }

    /** @return whether {@code v} is a finite number in the range */
    public boolean contains(double v) {
        return Double.isFinite(v) && (minExclusive ? v > min : v >= min) && v <= max;
    }

    /** @return {@code [min, max] unit} (or {@code (min, max]}) */
    public String describe() {
        return (minExclusive ? "(" : "[") + format(min) + ", " + format(max) + "]" + (unit.isEmpty() ? "" : " " + unit);
    }

    /**
     * @param value the value read (formatted as the input had it, for the message)
     * @return null when {@code v} is valid, else {@code must be in [min, max] unit, got value}
     */
    public String problem(double v, Object value) {
        return contains(v) ? null : "must be " + (Double.isFinite(v) ? "in " + describe() : "a finite number in "
                + describe()) + ", got " + value;
    }

    /** @return {@link #problem(double, Object)} with the value itself */
    public String problem(double v) {
        return problem(v, format(v));
    }

    /**
     * Checks a value.
     *
     * @param where names the value in the message: {@code source: path}
     * @return {@code v}
     * @throws IllegalArgumentException {@code where: must be in [min, max] unit, got v}
     */
    public double require(String where, double v) {
        String p = problem(v);
        if (p != null) {
            throw new IllegalArgumentException(where + ": " + p);
        }
        return v;
    }

    /** @return a number as a person would write it: integers without {@code .0}, else {@link Double#toString} */
    public static String format(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return Long.toString((long) v);
        }
        return Double.toString(v);
    }
}
