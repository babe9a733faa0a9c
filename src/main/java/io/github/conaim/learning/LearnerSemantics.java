package io.github.conaim.learning;

/**
 * Which Q-learning the {@link LearnerCodelet} runs.
 */
public enum LearnerSemantics {
    /**
     * Textbook tabular Q-learning ({@link QLearning}): uniform ε-exploration, random tie-breaks,
     * an update per transition as soon as its next state is known, and a terminal update (no
     * bootstrap) on a collision. The default of every stored run.
     */
    STANDARD,
    /**
     * The behaviour of CST 1.6's {@code br.unicamp.cst.learning.QLearning}, which the thesis used
     * ({@link CstQLearning}): "sticky" exploration, first-maximum ties in the table's iteration
     * order, unrecorded pairs, a bootstrap floored at 0, and a late update with no terminal case.
     * The ambiguous points are {@link CstOptions}.
     */
    CST
}
