package io.github.conaim.learning;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A tabular Q-learner over integer states and actions, as the {@link LearnerCodelet} drives it:
 * either {@link QLearning} ({@link LearnerSemantics#STANDARD}) or {@link CstQLearning}
 * ({@link LearnerSemantics#CST}). The update itself differs between the two (a transition update
 * with a terminal case, or CST's late update), so it is on the implementations, not here.
 */
public sealed interface TabularLearner permits QLearning, CstQLearning {

    /**
     * Builds a learner.
     *
     * @param semantics   which learner
     * @param options     the CST choices; ignored (may be null) for STANDARD, null means
     *                    {@link CstOptions#DEFAULTS} for CST
     * @param stateCount  number of states, positive
     * @param actionCount number of actions, positive (at most 64 for CST)
     * @param seed        seed of the learner's generator
     * @param actionNames one name per action, in Q-table order; CST's {@link CstOptions.TieOrder#NAME_HASH}
     *                    orders ties by them. Null is allowed for STANDARD
     * @return the learner, with α = 0.5, γ = 0.9, ε = 0.95
     * @throws IllegalArgumentException if the names do not match the action count, or a count is out of range
     */
    static TabularLearner create(LearnerSemantics semantics, CstOptions options, int stateCount, int actionCount,
            long seed, List<String> actionNames) {
        return create(semantics, options, StandardOptions.DEFAULTS, stateCount, actionCount, seed, actionNames);
    }

    /**
     * {@link #create(LearnerSemantics, CstOptions, int, int, long, List)} with the standard learner's
     * options beyond the thesis.
     *
     * @param standard the standard learner's options ({@link StandardOptions#DEFAULTS}: the thesis's);
     *                 the CST learner takes only the defaults
     * @throws IllegalArgumentException also if a CST learner is given options other than the defaults
     */
    static TabularLearner create(LearnerSemantics semantics, CstOptions options, StandardOptions standard,
            int stateCount, int actionCount, long seed, List<String> actionNames) {
        Objects.requireNonNull(semantics, "semantics");
        Objects.requireNonNull(standard, "standard");
        if (semantics == LearnerSemantics.CST && !standard.isDefault()) {
            throw new IllegalArgumentException("the CST learner has no initial value, exploration bonus or double Q"
                    + " (those are the standard learner's), got " + standard);
        }
        if (actionNames != null && actionNames.size() != actionCount) {
            throw new IllegalArgumentException(actionNames.size() + " action names for " + actionCount + " actions");
        }
        switch (semantics) {
            case STANDARD:
                return new QLearning(stateCount, actionCount, seed, standard);
            case CST:
                Objects.requireNonNull(actionNames, "CST semantics need the action names");
                return new CstQLearning(stateCount, actionCount, seed, options == null ? CstOptions.DEFAULTS : options,
                        actionNames);
            default:
                throw new IllegalStateException("unknown semantics " + semantics);
        }
    }

    /**
     * {@link #create(LearnerSemantics, CstOptions, int, int, long, List)} for an action set, named by
     * {@link Action#name()}.
     */
    static TabularLearner create(LearnerSemantics semantics, CstOptions options, int stateCount, ActionSet actions,
            long seed) {
        return create(semantics, options, StandardOptions.DEFAULTS, stateCount, actions, seed);
    }

    /**
     * {@link #create(LearnerSemantics, CstOptions, StandardOptions, int, int, long, List)} for an action
     * set, named by {@link Action#name()}.
     */
    static TabularLearner create(LearnerSemantics semantics, CstOptions options, StandardOptions standard,
            int stateCount, ActionSet actions, long seed) {
        List<String> names = new ArrayList<>(actions.size());
        for (Action a : actions.asList()) {
            names.add(a.name());
        }
        return create(semantics, options, standard, stateCount, actions.size(), seed, names);
    }

    /** @return which semantics this learner implements */
    LearnerSemantics semantics();

    /** @return the action chosen in {@code state} by the learner's exploration rule */
    int getAction(int state);

    /** @return Q(state, action); 0 for a pair never set */
    double getQ(int state, int action);

    /** Sets Q(state, action); CST's argument order. */
    void setQ(double value, int state, int action);

    /** @return the bootstrap value of {@code state}: max_a Q(state, a) (CST: floored at 0) */
    double maxQsl(int state);

    /** @return a copy of Q(state, ·) */
    double[] getActionValues(int state);

    /** Puts the table back to its initial content. */
    void clearQ();

    /** @return α */
    double getAlpha();

    /** @param alpha the learning rate, in [0, 1] */
    void setAlpha(double alpha);

    /** @return γ */
    double getGamma();

    /** @param gamma the discount factor, in [0, 1] */
    void setGamma(double gamma);

    /** @return ε, the probability of a random action, as last set */
    double getEpsilon();

    /** @param epsilon the probability of a random action, in [0, 1], whatever the learner's options */
    void setEpsilon(double epsilon);

    /**
     * Sets exploration from the value of a training schedule, as the learner's semantics read it:
     * the probability of a random action, except where the learner's options say otherwise
     * ({@link CstOptions#eMeaning()} of {@link CstQLearning}).
     *
     * @param v the schedule's value, in [0, 1]
     */
    default void setTrainingEpsilon(double v) {
        setEpsilon(v);
    }

    /** @return the generator's state, for a checkpoint */
    long getRandomState();

    /** @param state a value from {@link #getRandomState()} */
    void setRandomState(long state);

    /** Writes the learner's table (and whatever else it carries between calls) to {@code file}. */
    void storeQ(Path file) throws IOException;

    /** Replaces the table with the one in {@code file}, checked against this learner. */
    void recoverQ(Path file) throws IOException;

    /** @return the number of states */
    int getStatesCount();

    /** @return the number of actions */
    int getActionsCount();
}
