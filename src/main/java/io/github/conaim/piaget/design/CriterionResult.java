package io.github.conaim.piaget.design;

/**
 * The outcome of one criterion against measured metrics.
 *
 * @param criterion   the criterion
 * @param outcome     pass, fail, or missing (a metric it needs was not measured)
 * @param measured    the measured value, null if missing
 * @param reference   the value it was compared with, null if missing
 * @param explanation one line, e.g. "1692.66 > 692.66" or "metric 'x' was not measured"
 */
public record CriterionResult(EvaluationCriterion criterion, Outcome outcome, Double measured, Double reference,
        String explanation) {

    /** The outcome of a criterion. */
    public enum Outcome {
        /** The condition holds. */
        PASS,
        /** The condition does not hold, or a value is NaN. */
        FAIL,
        /** A metric the criterion needs was not measured. */
        MISSING
    }

    /** @return whether it passed */
    public boolean passed() {
        return outcome == Outcome.PASS;
    }
}
