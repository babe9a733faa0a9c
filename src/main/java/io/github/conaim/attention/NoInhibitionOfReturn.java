package io.github.conaim.attention;

/**
 * A control course for experiments: winners stay in the active list for as long as SPEC §5's
 * course lasts ({@link IorParameters#courseMs()}) but contribute nothing, so the attentional map
 * stays all ones and the salience map is the combined map. Keeping the winners for the same time
 * matters: a winner is recorded only when it differs from the most recent active one, so a course
 * that ended at once would record a "new" winner at every cycle.
 */
public final class NoInhibitionOfReturn implements InhibitionOfReturn {

    private final long courseMs;

    /** @param courseMs how long a winner stays active, ms (≥ 0) */
    public NoInhibitionOfReturn(long courseMs) {
        if (courseMs < 0) {
            throw new IllegalArgumentException("course length must be non-negative, got " + courseMs);
        }
        this.courseMs = courseMs;
    }

    /** @return a control whose winners stay active as long as {@code parameters}' course */
    public static NoInhibitionOfReturn lastingAs(IorParameters parameters) {
        return new NoInhibitionOfReturn(parameters.courseMs());
    }

    @Override
    public boolean isOver(Winner winner, long now) {
        return now - winner.firingTime() > courseMs;
    }

    @Override
    public void contribute(Winner winner, long now, double[] map) {
        // no excitation, no inhibition
    }

    /** @return how long a winner stays active, ms */
    public long courseMs() {
        return courseMs;
    }
}
