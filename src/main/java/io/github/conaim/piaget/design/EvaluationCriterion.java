package io.github.conaim.piaget.design;

import java.util.Map;
import java.util.Objects;

/**
 * One evaluation criterion (step 6 of Fig. 5.1: "identify the metrics that will evaluate each
 * experiment, i.e. the scenario overcoming criteria using the column 'Expected result'"): a
 * named metric, a comparison, and either a fixed threshold or another metric to compare with.
 *
 * @param name            the criterion's name, unique in its design
 * @param metric          the measured metric's key
 * @param comparison      how it is compared
 * @param threshold       the fixed value it is compared with, or null when {@code referenceMetric} is used
 * @param referenceMetric the other metric it is compared with, or null when {@code threshold} is used
 * @param description     what passing means and where the condition comes from
 */
public record EvaluationCriterion(String name, String metric, Comparison comparison, Double threshold,
        String referenceMetric, String description) {

    /** Checks that exactly one of threshold and reference metric is given. */
    public EvaluationCriterion {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(metric, "metric");
        Objects.requireNonNull(comparison, "comparison");
        Objects.requireNonNull(description, "description");
        if (name.isBlank() || metric.isBlank()) {
            throw new IllegalArgumentException("a criterion needs a name and a metric, got name '" + name
                    + "', metric '" + metric + "'");
        }
        if ((threshold == null) == (referenceMetric == null)) {
            throw new IllegalArgumentException("criterion '" + name
                    + "' needs exactly one of a threshold and a reference metric");
        }
        if (threshold != null && threshold.isNaN()) {
            throw new IllegalArgumentException("criterion '" + name + "' has a NaN threshold");
        }
    }

    /** @return metric compared with a fixed value */
    public static EvaluationCriterion threshold(String name, String metric, Comparison comparison, double value,
            String description) {
        return new EvaluationCriterion(name, metric, comparison, value, null, description);
    }

    /** @return metric compared with another metric */
    public static EvaluationCriterion relative(String name, String metric, Comparison comparison,
            String referenceMetric, String description) {
        return new EvaluationCriterion(name, metric, comparison, null, referenceMetric, description);
    }

    /** @return the condition as written, e.g. "test.rotate.SALIENCE > test.rotate.SONAR" */
    public String condition() {
        return metric + " " + comparison.symbol() + " "
                + (threshold != null ? format(threshold) : referenceMetric);
    }

    /**
     * @param measured the measured metrics by key
     * @return the outcome: MISSING if a metric it needs is absent, FAIL if one is NaN or the
     *         comparison does not hold, PASS otherwise
     */
    public CriterionResult evaluate(Map<String, Double> measured) {
        Double value = measured.get(metric);
        Double reference = threshold != null ? threshold : measured.get(referenceMetric);
        if (value == null || reference == null) {
            String absent = value == null ? metric : referenceMetric;
            return new CriterionResult(this, CriterionResult.Outcome.MISSING, value, reference,
                    "metric '" + absent + "' was not measured");
        }
        if (value.isNaN() || reference.isNaN()) {
            return new CriterionResult(this, CriterionResult.Outcome.FAIL, value, reference,
                    "metric '" + (value.isNaN() ? metric : referenceMetric) + "' is NaN");
        }
        boolean ok = comparison.holds(value, reference);
        return new CriterionResult(this, ok ? CriterionResult.Outcome.PASS : CriterionResult.Outcome.FAIL,
                value, reference, format(value) + " " + (ok ? "" : "not ") + comparison.symbol() + " " + format(reference));
    }

    static String format(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return String.valueOf((long) v);
        }
        return String.valueOf(v);
    }
}
