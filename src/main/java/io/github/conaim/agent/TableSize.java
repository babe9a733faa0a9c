package io.github.conaim.agent;

import io.github.conaim.core.io.MemoryBudget;
import io.github.conaim.learning.LearnerSemantics;

/**
 * The check a Q table's size gets before it is allocated, the one the command line makes for its
 * parameters: a table that would not fit in this JVM is refused with an
 * {@link IllegalArgumentException} naming the field, not an {@link OutOfMemoryError} later.
 */
final class TableSize {

    private TableSize() {
    }

    /** @return the bytes of a table of {@code states} × {@code actions} of {@code semantics}, saturated */
    static long bytes(long states, int actions, LearnerSemantics semantics) {
        long cells = MemoryBudget.times(states, actions, Double.BYTES);
        long extra = semantics == LearnerSemantics.CST ? MemoryBudget.times(states, Long.BYTES) : 0;
        return cells == Long.MAX_VALUE || extra == Long.MAX_VALUE ? Long.MAX_VALUE : cells + extra;
    }

    /**
     * @param tau the spec's τ, which sets the state count
     * @throws IllegalArgumentException naming {@code tau} when the table would not fit
     */
    static void require(int tau, long states, int actions, LearnerSemantics semantics) {
        MemoryBudget.require("field 'tau' = " + tau + ": a Q table of " + states + " states × " + actions + " actions",
                bytes(states, actions, semantics));
    }
}
