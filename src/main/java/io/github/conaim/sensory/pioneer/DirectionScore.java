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
     * {@code 1 − count / N}, a bounded rarity: a change few sensors share scores high, in [0, 1)
     * like {@link #AGREEMENT}, so that F1 and F2 keep comparable scales.
     */
    RARITY {
        @Override
        public double score(int count, int n) {
            return 1.0 - (double) count / n;
        }
    },

    /**
     * {@code N / count} in integer division, the rarity the group's application code computed
     * (docs/resolutions.md, "What the thesis's code did"): at least 1 and up to N (182 or 180 for the
     * laser, 8 for the sonar), so a rare laser change outweighs F2 ∈ [0, 1) many times over.
     */
    CODE_RARITY {
        @Override
        public double score(int count, int n) {
            return n / count;
        }

        @Override
        public boolean unitInterval() {
            return false;
        }
    };

    /**
     * @param count how many of the sensors share this sensor's direction, in [1, n]
     * @param n     how many sensors there are
     * @return the score: in [0, 1] when {@link #unitInterval()}, else in [1, n]
     */
    public abstract double score(int count, int n);

    /** @return whether every score lies in [0, 1] (so the salience map has the thesis's bounds) */
    public boolean unitInterval() {
        return true;
    }
}
