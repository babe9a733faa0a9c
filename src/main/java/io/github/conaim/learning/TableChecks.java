package io.github.conaim.learning;

/** The index and value checks the two tabular learners share. */
final class TableChecks {

    private TableChecks() {
    }

    /** @return the first cell of {@code state}'s row in a row-major table */
    static int row(int state, int stateCount, int actionCount) {
        if (state < 0 || state >= stateCount) {
            throw new IndexOutOfBoundsException("state " + state + " outside [0, " + stateCount + ")");
        }
        return state * actionCount;
    }

    /** @return the cell of (state, action) in a row-major table */
    static int cell(int state, int action, int stateCount, int actionCount) {
        if (action < 0 || action >= actionCount) {
            throw new IndexOutOfBoundsException("action " + action + " outside [0, " + actionCount + ")");
        }
        return row(state, stateCount, actionCount) + action;
    }

    static void requireFinite(double v, String what) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException(what + " must be finite, got " + v);
        }
    }

    static double requireUnit(double v, String what) {
        if (!(v >= 0.0 && v <= 1.0)) {
            throw new IllegalArgumentException(what + " must be in [0, 1], got " + v);
        }
        return v;
    }
}
