package io.github.conaim.behavior;

import java.util.OptionalInt;

/**
 * Reads the attentional winner's index ξ from the information of the winner memory. The default,
 * {@link #INDEX}, reads an {@link Integer} (or any {@link Number}); the attention package's own
 * winner type plugs in with a lambda, e.g. {@code info -> OptionalInt.of(((Winner) info).index())}.
 */
@FunctionalInterface
public interface WinnerReader {

    /** Null or a negative number: no winner; a number: its int value; anything else: an error. */
    WinnerReader INDEX = info -> {
        if (info == null) {
            return OptionalInt.empty();
        }
        if (info instanceof Number) {
            int i = ((Number) info).intValue();
            return i < 0 ? OptionalInt.empty() : OptionalInt.of(i);
        }
        throw new IllegalStateException("the winner memory holds a " + info.getClass().getName()
                + ", not an index; give the rotate behaviour a WinnerReader for it");
    };

    /**
     * @param info the winner memory's information
     * @return the winner's index, or empty when there is no winner yet
     */
    OptionalInt winnerIndex(Object info);
}
