package io.github.conaim.learning;

import java.util.EnumSet;
import java.util.Objects;
import java.util.Set;

/**
 * Compact sonar encoders beyond the thesis: a few digits of what avoiding an obstacle needs, read
 * from the range sensors alone, so that a non-attentive agent (EXP01, EXP04) has a state that 1000
 * episodes can fill. With n range sensors, τ levels of width λ, and the central sensors
 * {@code from..to} (2..5 of the Pioneer's 8; index 0 points left):
 * <ul>
 *   <li>{@link Layout#SECTORS}: the level {@code min(τ − 1, ⌊m/λ⌋)} of the smallest normalised
 *       reading m of each of three sectors, left (0..from−1), ahead (from..to) and right (to+1..n−1):
 *       state {@code left + τ·ahead + τ²·right}, τ³ states (125 for τ = 5);</li>
 *   <li>{@link Layout#NEAREST}: the index i of the sensor with the smallest reading (the lowest index
 *       on a tie) crossed with that reading's level: state {@code i + n·level}; when every reading is
 *       ≥ 1 (nothing in range) the one state {@code n·τ}: n·τ + 1 states (41 for the Pioneer and τ = 5).
 *       It is the sonar's own "focus", the non-attentive counterpart of {@link FocusEncoder}.</li>
 * </ul>
 */
public final class CompactSonarEncoder implements StateEncoder {

    /** Which digits the state holds. */
    public enum Layout {
        /** Clearance left, ahead and right. */
        SECTORS,
        /** The nearest sensor's index and its clearance. */
        NEAREST
    }

    private final Layout layout;
    private final Shape shape;
    private final int n;
    private final int tau;
    private final int stateCount;

    /**
     * @param layout which digits the state holds
     * @param shape  the body's sensors and the levels
     * @throws IllegalArgumentException if a sector would be empty or the count overflows an int
     */
    public CompactSonarEncoder(Layout layout, Shape shape) {
        this.layout = Objects.requireNonNull(layout, "layout");
        this.shape = Objects.requireNonNull(shape, "shape");
        this.n = shape.sonarCount();
        this.tau = shape.tau();
        if (layout == Layout.SECTORS && (shape.centralFrom() < 1 || shape.centralTo() > n - 2)) {
            throw new IllegalArgumentException("sectors need sensors left and right of the central "
                    + shape.centralFrom() + ".." + shape.centralTo() + ", and there are " + n);
        }
        long count = stateCount(layout, n, tau);
        if (count > Integer.MAX_VALUE) {
            throw new IllegalArgumentException(layout + " sonar states for " + n + " sensors and tau " + tau
                    + " do not fit in an int");
        }
        this.stateCount = (int) count;
    }

    /** @return the state count, {@link Long#MAX_VALUE} when it overflows a long */
    static long stateCount(Layout layout, int sonarCount, int tau) {
        if (layout == Layout.NEAREST) {
            return (long) sonarCount * tau + 1;
        }
        long t = tau;
        return t > 2_000_000L ? Long.MAX_VALUE : t * t * t;
    }

    /** @return which digits the state holds */
    public Layout layout() {
        return layout;
    }

    @Override
    public Set<Input> inputs() {
        return EnumSet.of(Input.SONAR);
    }

    @Override
    public int stateCount() {
        return stateCount;
    }

    @Override
    public int encode(Readings r) {
        double[] sonar = r.sonar();
        check(sonar);
        if (layout == Layout.SECTORS) {
            int from = shape.centralFrom();
            int to = shape.centralTo();
            int left = level(min(sonar, 0, from - 1));
            int ahead = level(min(sonar, from, to));
            int right = level(min(sonar, to + 1, n - 1));
            return left + tau * ahead + tau * tau * right;
        }
        int nearest = 0;
        for (int i = 1; i < n; i++) {
            if (sonar[i] < sonar[nearest]) {
                nearest = i;
            }
        }
        if (sonar[nearest] >= 1.0) {
            return n * tau;
        }
        return nearest + n * level(sonar[nearest]);
    }

    private int level(double v) {
        return StateDiscretiser.level(Math.min(1.0, v), tau, shape.lambda());
    }

    private static double min(double[] v, int a, int b) {
        double m = Double.POSITIVE_INFINITY;
        for (int i = a; i <= b; i++) {
            m = Math.min(m, v[i]);
        }
        return m;
    }

    private void check(double[] v) {
        StateDiscretiser.requireReadings(v, n, "sonar", "the " + layout + " sonar encoder");
    }

    @Override
    public String toString() {
        return "CompactSonarEncoder[" + layout + ", sensors=" + n + ", tau=" + tau + ", lambda=" + shape.lambda()
                + ", states=" + stateCount + "]";
    }
}
