package io.github.conaim.learning;

import java.util.Objects;

/**
 * The reward of one executed action; pluggable into {@link LearnerCodelet}. It sees the whole
 * {@link Step}: the action, the state it was chosen in, the state it led to and whether it ended
 * in a collision. The thesis's rewards (eq. 7.3) are {@link ActionRewards}.
 *
 * <pre>{@code
 * // 1 for every step that did not collide, −10 for the one that did
 * RewardFunction survive = step -> step.collided() ? -10.0 : 1.0;
 * // a reward of the action alone, as eq. 7.3's
 * RewardFunction perAction = RewardFunction.ofAction((action, collided) -> collided ? 0.0 : 0.5);
 * }</pre>
 */
@FunctionalInterface
public interface RewardFunction {

    /**
     * @param step the executed action and what it led to
     * @return the reward, finite
     */
    double reward(Step step);

    /**
     * One executed action as the learner saw it.
     *
     * @param action    the action that was executed
     * @param state     the discretised state it was chosen in
     * @param nextState the discretised state observed after it, or {@link #NONE} when the
     *                  learner rewards the action before observing it (the terminal step of
     *                  STANDARD semantics, and CST's SHIFTED alignment)
     * @param collided  whether the step ended in a collision (the terminal step)
     */
    record Step(Action action, int state, int nextState, boolean collided) {

        /** The {@code nextState} of a step whose outcome state was not observed. */
        public static final int NONE = -1;

        /** @throws NullPointerException if the action is null */
        public Step {
            Objects.requireNonNull(action, "action");
        }

        /** @return whether {@link #nextState()} is an observed state */
        public boolean hasNextState() {
            return nextState >= 0;
        }
    }

    /** A reward of the action and the collision alone. */
    @FunctionalInterface
    interface OfAction {
        /**
         * @param action   the action that was executed
         * @param collided whether the step ended in a collision
         * @return the reward, finite
         */
        double reward(Action action, boolean collided);
    }

    /**
     * @param f a reward of the action and the collision alone
     * @return the reward function that ignores the states
     */
    static RewardFunction ofAction(OfAction f) {
        Objects.requireNonNull(f, "f");
        return step -> f.reward(step.action(), step.collided());
    }
}
