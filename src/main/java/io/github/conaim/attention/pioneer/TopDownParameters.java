package io.github.conaim.attention.pioneer;

/**
 * The top-down half of the Pioneer pathway, beyond the thesis (its Chapter 8 asks for "a Top-down
 * mechanism that would act in the absence of salient stimuli"): a goal memory weights the 8
 * directions, and that top-down feature map joins the combined map with its own weight. Off by
 * default ({@link #OFF}), so that every thesis run is unchanged.
 *
 * @param enabled whether the pathway has a top-down map
 * @param weight  the top-down map's initial weight in the combined map (the last element of the
 *                weights memory, which a top-down codelet may rewrite)
 * @param goal    who writes the goal memory
 */
public record TopDownParameters(boolean enabled, double weight, Goal goal) {

    /** Who writes the goal. */
    public enum Goal {
        /** The agent or the user, through the goal memory ({@code AttentionPathway.setGoal}). */
        WRITTEN,
        /**
         * The pathway itself, every cycle before the top-down map: weight 1 towards the sonar
         * with the longest reading, the direction of most free space
         * ({@link TopDownFeatureMapCodelet#mostFreeSpace(double[])}), 0 elsewhere.
         */
        MOST_FREE_SPACE
    }

    /** The thesis pathway: no top-down map. */
    public static final TopDownParameters OFF = new TopDownParameters(false, 1.0, Goal.WRITTEN);

    /** @throws IllegalArgumentException if the weight is not finite */
    public TopDownParameters {
        if (!Double.isFinite(weight)) {
            throw new IllegalArgumentException("the top-down weight must be finite, got " + weight);
        }
        java.util.Objects.requireNonNull(goal, "goal");
    }

    /**
     * @param weight the top-down map's weight in the combined map
     * @return a top-down map with that weight, its goal written by the agent or the user
     */
    public static TopDownParameters on(double weight) {
        return new TopDownParameters(true, weight, Goal.WRITTEN);
    }

    /**
     * @param weight the top-down map's weight in the combined map
     * @return a top-down map with that weight, its goal the direction of most free space
     */
    public static TopDownParameters towardsFreeSpace(double weight) {
        return new TopDownParameters(true, weight, Goal.MOST_FREE_SPACE);
    }
}
