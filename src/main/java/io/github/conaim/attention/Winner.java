package io.github.conaim.attention;

import java.util.Objects;

/**
 * A winner of CONAIM's attentional competition (thesis §3.2.1: the 3-tuple {ξ, t, (0, 1)}):
 * the index of the winning element of the salience map, its firing time on the mind's clock, and
 * whether an exogenous (bottom-up) or endogenous (top-down) process caused the firing.
 *
 * @param index      ξ, the 0-based index into the salience map
 * @param firingTime t, mind-clock ms
 * @param origin     what caused the firing
 */
public record Winner(int index, long firingTime, Origin origin) {

    /** What caused a winner's firing. */
    public enum Origin {
        /** Bottom-up: the stimulus (salience) itself. */
        EXOGENOUS,
        /** Top-down: a goal of the agent. */
        ENDOGENOUS
    }

    /** @throws IllegalArgumentException if {@code index} is negative */
    public Winner {
        if (index < 0) {
            throw new IllegalArgumentException("winner index must be non-negative, got " + index);
        }
        Objects.requireNonNull(origin, "origin");
    }
}
