package io.github.conaim.piaget.design;

import java.util.List;
import java.util.Map;

/**
 * A design's criteria evaluated against measured metrics.
 *
 * @param designId the design
 * @param results  one per criterion, in the design's order
 */
public record Evaluation(String designId, List<CriterionResult> results) {

    /** Copies the list. */
    public Evaluation {
        results = List.copyOf(results);
    }

    /**
     * @param designId the design
     * @param criteria its criteria
     * @param measured the measured metrics
     * @return the evaluation
     */
    public static Evaluation of(String designId, List<EvaluationCriterion> criteria, Map<String, Double> measured) {
        return new Evaluation(designId, criteria.stream().map(c -> c.evaluate(measured)).toList());
    }

    /** @return whether every criterion passed (none failed or missing) */
    public boolean passed() {
        return results.stream().allMatch(CriterionResult::passed);
    }

    /** @return how many criteria had this outcome */
    public long count(CriterionResult.Outcome outcome) {
        return results.stream().filter(r -> r.outcome() == outcome).count();
    }
}
