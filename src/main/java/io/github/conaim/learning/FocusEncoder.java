package io.github.conaim.learning;

import java.util.EnumSet;
import java.util.Objects;
import java.util.Set;

/**
 * Attentional state encoders beyond the thesis: the focus of attention (the winner's index, or
 * none) crossed with what avoiding an obstacle needs, the clearance ahead. With n range sensors and
 * τ levels of width λ:
 * <ul>
 *   <li>the focus digit {@code w}: the winner's index 0..n−1, or n when there is none (n + 1 values);</li>
 *   <li>the clearance ahead {@code c}: the level {@code min(τ − 1, ⌊m/λ⌋)} of m, the smallest
 *       normalised reading of the central sensors (indices 2..5 of the Pioneer's 8);</li>
 *   <li>with {@link Detail#WINNER_CLEARANCE}, {@code d}: the level of the winner's own normalised
 *       reading; with {@link Detail#WINNER_SALIENCE}, the level of the winner's raw salience
 *       value (negative values level 0); 0 when there is no winner.</li>
 * </ul>
 * The state is {@code w + (n + 1)·c}, plus {@code (n + 1)·τ·d} with a detail: 45 states for the
 * Pioneer with τ = 5, and 225 with a detail.
 */
public final class FocusEncoder implements StateEncoder {

    /** What the third digit holds, if any. */
    public enum Detail {
        /** Focus × clearance ahead. */
        NONE,
        /** Focus × clearance ahead × the winner's own clearance. */
        WINNER_CLEARANCE,
        /** Focus × clearance ahead × the winner's salience level. */
        WINNER_SALIENCE
    }

    private final Detail detail;
    private final int n;
    private final int tau;
    private final double lambda;
    private final int from;
    private final int to;
    private final int stateCount;

    /**
     * @param detail what the third digit holds
     * @param shape  the body's sensors and the levels
     * @throws IllegalArgumentException if the state count overflows an int
     */
    public FocusEncoder(Detail detail, Shape shape) {
        this.detail = Objects.requireNonNull(detail, "detail");
        Objects.requireNonNull(shape, "shape");
        this.n = shape.sonarCount();
        this.tau = shape.tau();
        this.lambda = shape.lambda();
        this.from = shape.centralFrom();
        this.to = shape.centralTo();
        long count = stateCount(detail, n, tau);
        if (count > Integer.MAX_VALUE) {
            throw new IllegalArgumentException(detail + " focus states for " + n + " sensors and tau " + tau
                    + " do not fit in an int");
        }
        this.stateCount = (int) count;
    }

    /** @return the state count, {@link Long#MAX_VALUE} when it overflows a long */
    static long stateCount(Detail detail, int sonarCount, int tau) {
        long c = (sonarCount + 1L) * tau; // two ints: no overflow
        if (detail == Detail.NONE) {
            return c;
        }
        return c > Long.MAX_VALUE / tau ? Long.MAX_VALUE : c * tau;
    }

    /** @return what the third digit holds */
    public Detail detail() {
        return detail;
    }

    @Override
    public Set<Input> inputs() {
        return detail == Detail.WINNER_SALIENCE ? EnumSet.of(Input.WINNER, Input.SONAR, Input.SALIENCE)
                : EnumSet.of(Input.WINNER, Input.SONAR);
    }

    @Override
    public int stateCount() {
        return stateCount;
    }

    @Override
    public int encode(Readings r) {
        double[] sonar = r.sonar();
        check(sonar, "sonar");
        int winner = r.winner();
        if (winner < -1 || winner >= n) {
            throw new IllegalArgumentException("winner " + winner + " is not an index of the " + n + " directions or -1");
        }
        double nearest = Double.POSITIVE_INFINITY;
        for (int i = from; i <= to; i++) {
            nearest = Math.min(nearest, sonar[i]);
        }
        int w = winner < 0 ? n : winner;
        int ahead = StateDiscretiser.level(Math.min(1.0, nearest), tau, lambda);
        int e = w + (n + 1) * ahead;
        if (detail == Detail.NONE) {
            return e;
        }
        int d = 0;
        if (winner >= 0) {
            if (detail == Detail.WINNER_CLEARANCE) {
                d = StateDiscretiser.level(Math.min(1.0, sonar[winner]), tau, lambda);
            } else {
                double[] salience = r.salience();
                check(salience, "salience");
                d = StateDiscretiser.level(salience[winner], tau, lambda);
            }
        }
        return e + (n + 1) * tau * d;
    }

    private void check(double[] v, String what) {
        StateDiscretiser.requireReadings(v, n, what, "the focus encoder");
    }

    @Override
    public String toString() {
        return "FocusEncoder[" + detail + ", sensors=" + n + ", tau=" + tau + ", lambda=" + lambda + ", states="
                + stateCount + "]";
    }
}
