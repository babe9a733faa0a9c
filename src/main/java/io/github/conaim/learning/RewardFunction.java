package io.github.conaim.learning;

/** The reward of one executed action; pluggable into {@link LearnerCodelet}. */
@FunctionalInterface
public interface RewardFunction {

    /**
     * @param action   the action that was executed
     * @param collided whether the step ended in a collision (the terminal step)
     * @return the reward, finite
     */
    double reward(Action action, boolean collided);
}
