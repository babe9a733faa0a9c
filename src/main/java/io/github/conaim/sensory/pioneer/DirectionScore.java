package io.github.conaim.sensory.pioneer;

/**
 * How the direction feature map F1 scores a sensor's change of direction (SPEC §4, eqs. 6.2–6.3):
 * from {@code count}, how many of the {@code N} sensors of its kind changed in the same direction
 * (approaching, receding or unchanged).
 */
public enum DirectionScore {

    /** {@code count / N}, eq. 6.2 as printed: a change shared by many sensors scores high. Default. */
    AGREEMENT {
        @Override
        public double score(int count, int n) {
            return (double) count / n;
        }
    },

    /**
     * {@code 1 − count / N}, the rarity the group's earlier application code scored: a change few
     * sensors share scores high.
     */
    RARITY {
        @Override
        public double score(int count, int n) {
            return 1.0 - (double) count / n;
        }
    };

    /**
     * @param count how many of the sensors share this sensor's direction, in [1, n]
     * @param n     how many sensors there are
     * @return the score, in [0, 1]
     */
    public abstract double score(int count, int n);
}
