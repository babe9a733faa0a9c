package io.github.conaim.experiment;

import io.github.conaim.core.io.MemoryBudget;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import java.util.List;

/**
 * The memory a learning run's Q table takes, and the check that the tables of the runs held at
 * once fit in this JVM, before anything runs.
 */
public final class QTableBudget {

    private QTableBudget() {
    }

    /**
     * The bytes of the Q table {@code params} give {@code configuration}'s learner: states ×
     * actions doubles, plus one long per state for the CST learner's bookkeeping.
     *
     * @return the count, {@link Long#MAX_VALUE} when it overflows
     */
    public static long bytes(ExperimentConfig params, Configuration configuration) {
        long states = configuration.mode().stateCount(params.learner().tau(), StateDiscretiser.DEFAULT_DIMENSION);
        long cells = MemoryBudget.times(states, configuration.experiment().actions().size(), Double.BYTES);
        long extra = params.learner().semantics() == LearnerSemantics.CST ? MemoryBudget.times(states, Long.BYTES) : 0;
        return cells == Long.MAX_VALUE || extra == Long.MAX_VALUE ? Long.MAX_VALUE : cells + extra;
    }

    /**
     * Refuses parameters whose Q tables would not fit in this JVM: the largest table among
     * {@code configurations} times the runs held in memory at once.
     *
     * @param parallel runs at the same time (worker threads)
     * @throws IllegalArgumentException naming {@code tau} and the size it would need
     */
    public static void require(ExperimentConfig params, List<Configuration> configurations, int parallel) {
        long most = 0;
        Configuration worst = null;
        for (Configuration c : configurations) {
            long b = bytes(params, c);
            if (worst == null || b > most) {
                most = b;
                worst = c;
            }
        }
        if (worst == null) {
            return;
        }
        int tau = params.learner().tau();
        long states = worst.mode().stateCount(tau, StateDiscretiser.DEFAULT_DIMENSION);
        MemoryBudget.require("field 'tau' = " + tau + ": " + worst.slug() + "'s Q table of "
                + (states == Long.MAX_VALUE ? "more than 9e18" : Long.toString(states)) + " states × "
                + worst.experiment().actions().size() + " actions" + (parallel > 1 ? " × " + parallel
                + " runs in parallel (--jobs)" : ""), MemoryBudget.times(most, Math.max(1, parallel)));
    }
}
