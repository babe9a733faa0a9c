package io.github.conaim.learning;

/**
 * Options of the standard learner ({@link QLearning}) beyond the thesis, all off by default
 * ({@link #DEFAULTS}: the thesis's learner, SPEC §6):
 *
 * @param initialValue     the value every Q(s, a) starts at, and {@link QLearning#clearQ()} puts back
 *                         (optimistic initial values when positive); 0 in the thesis
 * @param explorationBonus β of a count-based exploration bonus: a training update of (s, a) learns
 *                         from {@code r + β/√n(s, a)}, n(s, a) the number of training updates of the
 *                         pair so far, this one included; never in a test run; 0 is none
 * @param doubleQ          double Q-learning (van Hasselt 2010): two tables A and B; each update
 *                         draws one of them with the learner's generator and moves it towards
 *                         {@code r + γ·other(s', argmax_a' this(s', a'))}; the agent acts on the
 *                         mean of the two
 */
public record StandardOptions(double initialValue, double explorationBonus, boolean doubleQ) {

    /** The thesis's learner: tables start at 0, no bonus, one table. */
    public static final StandardOptions DEFAULTS = new StandardOptions(0.0, 0.0, false);

    /** @throws IllegalArgumentException if the initial value is not finite or the bonus is negative or not finite */
    public StandardOptions {
        TableChecks.requireFinite(initialValue, "initialValue");
        if (!(explorationBonus >= 0) || !Double.isFinite(explorationBonus)) {
            throw new IllegalArgumentException("explorationBonus must be finite and not negative, got "
                    + explorationBonus);
        }
    }

    /** @return whether these are the thesis's learner's: all off */
    public boolean isDefault() {
        return equals(DEFAULTS);
    }

    /** @return these options with another initial value */
    public StandardOptions withInitialValue(double v) {
        return new StandardOptions(v, explorationBonus, doubleQ);
    }

    /** @return these options with another exploration bonus */
    public StandardOptions withExplorationBonus(double beta) {
        return new StandardOptions(initialValue, beta, doubleQ);
    }

    /** @return these options with double Q-learning on or off */
    public StandardOptions withDoubleQ(boolean on) {
        return new StandardOptions(initialValue, explorationBonus, on);
    }
}
