package io.github.conaim.learning;

import java.util.EnumSet;
import java.util.Objects;
import java.util.Set;

/**
 * An attentional state encoder beyond the thesis that makes the salience ranking carry what
 * avoiding needs: where the most salient direction is, how clear it is, and how clear the way
 * ahead is. With n range sensors (index 0 points left), τ levels of width λ and the central
 * sensors {@code from..to} (2..5 of the Pioneer's 8):
 * <ul>
 *   <li>the sector {@code g} of the most salient direction i (the largest value of the salience map
 *       L, the lowest index on a tie): 0 left (i &lt; from), 1 ahead (from ≤ i ≤ to), 2 right
 *       (i &gt; to); 3 when the map is flat (every value equal: no direction stands out);</li>
 *   <li>its clearance {@code d}: the level {@code min(τ − 1, ⌊s_i/λ⌋)} of sensor i's normalised
 *       reading; 0 when the map is flat;</li>
 *   <li>the clearance ahead {@code f}: the level of the smallest central reading.</li>
 * </ul>
 * The state is {@code g + 4·d + 4τ·f}: 4τ² states, 100 for τ = 5, of which 2τ² + τ(τ + 1)/2 + τ = 70
 * occur (ahead, d ≥ f: the salient sensor is one of the central ones). It
 * reads the bottom-up map itself, not the attentional winner (which inhibition of return moves on),
 * and sectors instead of sensor indices, so that it stays small enough to learn in 1000 episodes.
 */
public final class SalientClearanceEncoder implements StateEncoder {

    /** The sector digit of a flat salience map. */
    public static final int NO_DIRECTION = 3;

    private final int n;
    private final int tau;
    private final double lambda;
    private final int from;
    private final int to;
    private final int stateCount;

    /**
     * @param shape the body's sensors and the levels
     * @throws IllegalArgumentException if the state count overflows an int
     */
    public SalientClearanceEncoder(Shape shape) {
        Objects.requireNonNull(shape, "shape");
        this.n = shape.sonarCount();
        this.tau = shape.tau();
        this.lambda = shape.lambda();
        this.from = shape.centralFrom();
        this.to = shape.centralTo();
        long count = stateCount(tau);
        if (count > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("salient-clearance states for tau " + tau + " do not fit in an int");
        }
        this.stateCount = (int) count;
    }

    /** @return the state count 4τ² */
    static long stateCount(int tau) {
        return 4L * tau * tau;
    }

    @Override
    public Set<Input> inputs() {
        return EnumSet.of(Input.SALIENCE, Input.SONAR);
    }

    @Override
    public int stateCount() {
        return stateCount;
    }

    @Override
    public int encode(Readings r) {
        double[] sonar = r.sonar();
        double[] salience = r.salience();
        StateDiscretiser.requireReadings(sonar, n, "sonar", "the salient-clearance encoder");
        StateDiscretiser.requireReadings(salience, n, "salience", "the salient-clearance encoder");
        int top = 0;
        double low = salience[0];
        for (int i = 1; i < n; i++) {
            if (salience[i] > salience[top]) {
                top = i;
            }
            low = Math.min(low, salience[i]);
        }
        double ahead = Double.POSITIVE_INFINITY;
        for (int i = from; i <= to; i++) {
            ahead = Math.min(ahead, sonar[i]);
        }
        int f = level(ahead);
        if (!(salience[top] > low)) {
            return NO_DIRECTION + 4 * tau * f;
        }
        int g = top < from ? 0 : top <= to ? 1 : 2;
        return g + 4 * level(sonar[top]) + 4 * tau * f;
    }

    private int level(double v) {
        return StateDiscretiser.level(Math.min(1.0, v), tau, lambda);
    }

    @Override
    public String toString() {
        return "SalientClearanceEncoder[sensors=" + n + ", tau=" + tau + ", lambda=" + lambda + ", states="
                + stateCount + "]";
    }
}
