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
     * One executed action, as the reward function sees it: the value a {@link RewardFunction} is
     * asked to reward. Each executed action is rewarded once, by one {@code Step}, built by whoever
     * credits the reward:
     * <ul>
     *   <li>{@link LearnerCodelet}, STANDARD semantics: in the cycle after the action, when the
     *       state it led to has been perceived ({@code nextState} that state, {@code collided}
     *       false); for the action that collided, by {@link LearnerCodelet#endEpisodeTerminal()},
     *       before any state after it is perceived ({@code nextState} {@link #NONE},
     *       {@code collided} true); a truncated episode's last action in the final cycle, with the
     *       state after it;</li>
     *   <li>{@link LearnerCodelet}, CST semantics: ALIGNED alignment as STANDARD, except that the
     *       colliding action too is rewarded in the final cycle, with the post-collision state;
     *       SHIFTED alignment rewards each action in the cycle that chooses it, before it is
     *       executed ({@code state} the state it is chosen in, {@code nextState} {@link #NONE},
     *       {@code collided} false), and the colliding action once more in the final cycle, with
     *       the post-collision state and {@code collided} true (a truncated episode's last action
     *       earns nothing more);</li>
     *   <li>{@code agent.Environment.step}: after the body has carried out the action and the mind
     *       has sensed again, with the state observed after it, for every step, the colliding one
     *       included (a state is always observed there).</li>
     * </ul>
     *
     * @param action    the action that was executed (or, CST SHIFTED, is about to be), one of the
     *                  agent's {@link ActionSet}; never null
     * @param state     the discretised state (the {@link StateEncoder}'s index) the action was
     *                  chosen in
     * @param nextState the discretised state observed after it, or {@link #NONE} when the
     *                  learner rewards the action before observing it (the terminal step of
     *                  STANDARD semantics, and CST's SHIFTED alignment); see {@link #hasNextState()}
     * @param collided  whether the step ended in a collision: true only for the episode's terminal
     *                  step, the body's collision flag after the action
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
