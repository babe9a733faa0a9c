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
 */
public record TopDownParameters(boolean enabled, double weight) {

    /** The thesis pathway: no top-down map. */
    public static final TopDownParameters OFF = new TopDownParameters(false, 1.0);

    /** @throws IllegalArgumentException if the weight is not finite */
    public TopDownParameters {
        if (!Double.isFinite(weight)) {
            throw new IllegalArgumentException("the top-down weight must be finite, got " + weight);
        }
    }

    /**
     * @param weight the top-down map's weight in the combined map
     * @return a top-down map with that weight
     */
    public static TopDownParameters on(double weight) {
        return new TopDownParameters(true, weight);
    }
}
