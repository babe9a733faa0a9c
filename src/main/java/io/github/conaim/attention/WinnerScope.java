package io.github.conaim.attention;

/**
 * Which salience maps the winner-takes-all of {@link DecisionMakingCodelet} looks at.
 */
public enum WinnerScope {
    /** ξ = argmax of the current map L(t) (SPEC §5): the lowest index on ties, none when max ≤ 0. */
    CURRENT_MAP,
    /**
     * ξ = the index of the greatest value over the last maps the decision maker has seen (the
     * current one and up to the sensor buffers' size minus one before it, oldest first, each from
     * index 0): the first of equal maxima wins, none when no value is positive. A strong value keeps
     * winning for as many cycles as the buffer is long. The group's code (docs/resolutions.md,
     * "What the thesis's code did").
     */
    BUFFER
}
