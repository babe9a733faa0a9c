package io.github.conaim.experiment.run;

import java.util.Arrays;

/**
 * The attentional state of one cognitive cycle of a test run: the salience map L(t) and the
 * winner's index, as plotted over time (SPEC §5).
 *
 * @param tMs      simulated time of the cycle, ms
 * @param salience the salience map, one value per sonar direction ({@value #SIZE} values)
 * @param winner   index of the winner in [0, {@value #SIZE}), or {@link #NO_WINNER}
 */
public record AttentionSample(long tMs, double[] salience, int winner) {

    /** Entries of the salience map: one per front sonar of the Pioneer. */
    public static final int SIZE = 8;
    /** Winner index of a cycle without a winner. */
    public static final int NO_WINNER = -1;

    /**
     * Copies the map, so the record stays a value.
     *
     * @throws IllegalArgumentException if the map has not {@value #SIZE} finite values or the
     *                                  winner is outside [−1, {@value #SIZE})
     */
    public AttentionSample {
        if (salience == null || salience.length != SIZE) {
            throw new IllegalArgumentException("a salience map has " + SIZE + " values, got "
                    + (salience == null ? "null" : salience.length));
        }
        salience = salience.clone();
        for (int i = 0; i < SIZE; i++) {
            if (!Double.isFinite(salience[i])) {
                throw new IllegalArgumentException("salience" + i + " must be finite, got " + salience[i]);
            }
        }
        if (winner < NO_WINNER || winner >= SIZE) {
            throw new IllegalArgumentException("winner must be -1 (none) or in [0, " + SIZE + "), got " + winner);
        }
    }

    @Override
    public double[] salience() {
        return salience.clone();
    }

    /** @return salience value {@code i} */
    public double salience(int i) {
        return salience[i];
    }

    /** @return whether the cycle had a winner */
    public boolean hasWinner() {
        return winner != NO_WINNER;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof AttentionSample s && tMs == s.tMs && winner == s.winner
                && Arrays.equals(salience, s.salience);
    }

    @Override
    public int hashCode() {
        return (Long.hashCode(tMs) * 31 + winner) * 31 + Arrays.hashCode(salience);
    }

    @Override
    public String toString() {
        return "t=" + tMs + " salience=" + Arrays.toString(salience) + " winner=" + winner;
    }
}
