package io.github.conaim.piaget.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.piaget.design.CriterionResult.Outcome;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class EvaluationCriterionTest {

    @Test
    void comparisonsHoldAsTheirSymbolsSay() {
        assertTrue(Comparison.GT.holds(2, 1));
        assertFalse(Comparison.GT.holds(1, 1));
        assertTrue(Comparison.GE.holds(1, 1));
        assertTrue(Comparison.LT.holds(0.5, 1));
        assertFalse(Comparison.LT.holds(1, 1));
        assertTrue(Comparison.LE.holds(1, 1));
        assertTrue(Comparison.EQ.holds(3, 3));
        assertFalse(Comparison.EQ.holds(3, 3.0000001));
        for (Comparison c : Comparison.values()) {
            assertFalse(c.holds(Double.NaN, 1), c.name());
        }
    }

    @Test
    void aThresholdCriterionPassesAndFails() {
        EvaluationCriterion c = EvaluationCriterion.threshold("reduction", "state.inputReduction", Comparison.GE, 0.95, "d");
        assertEquals("state.inputReduction >= 0.95", c.condition());
        CriterionResult pass = c.evaluate(Map.of("state.inputReduction", 1 - 8.0 / 188)); // 0.957...
        assertEquals(Outcome.PASS, pass.outcome());
        assertEquals(0.95, pass.reference());
        CriterionResult fail = c.evaluate(Map.of("state.inputReduction", 1 - 16.0 / 188)); // 0.914...
        assertEquals(Outcome.FAIL, fail.outcome());
        assertTrue(fail.explanation().contains("not >="), fail.explanation());
    }

    @Test
    void aRelativeCriterionComparesTwoMeasuredMetrics() {
        EvaluationCriterion c = EvaluationCriterion.relative("beats", "a", Comparison.GT, "b", "d");
        assertEquals("a > b", c.condition());
        assertEquals(Outcome.PASS, c.evaluate(Map.of("a", 1692.66, "b", 692.66)).outcome());
        assertEquals(Outcome.FAIL, c.evaluate(Map.of("a", 692.66, "b", 692.66)).outcome());
        assertEquals("1692.66 > 692.66", c.evaluate(Map.of("a", 1692.66, "b", 692.66)).explanation());
    }

    @Test
    void missingAndNaNMetricsNeverPass() {
        EvaluationCriterion c = EvaluationCriterion.relative("beats", "a", Comparison.GT, "b", "d");
        CriterionResult missing = c.evaluate(Map.of("a", 2.0));
        assertEquals(Outcome.MISSING, missing.outcome());
        assertEquals("metric 'b' was not measured", missing.explanation());
        assertNull(missing.reference());
        CriterionResult nan = c.evaluate(Map.of("a", Double.NaN, "b", 1.0));
        assertEquals(Outcome.FAIL, nan.outcome());
        assertEquals("metric 'a' is NaN", nan.explanation());
    }

    @Test
    void exactlyOneOfThresholdAndReferenceMetric() {
        assertThrows(IllegalArgumentException.class,
                () -> new EvaluationCriterion("x", "m", Comparison.GT, 1.0, "r", "d"));
        assertThrows(IllegalArgumentException.class,
                () -> new EvaluationCriterion("x", "m", Comparison.GT, null, null, "d"));
        assertThrows(IllegalArgumentException.class,
                () -> EvaluationCriterion.threshold("x", "m", Comparison.GT, Double.NaN, "d"));
        assertThrows(IllegalArgumentException.class,
                () -> EvaluationCriterion.threshold(" ", "m", Comparison.GT, 1, "d"));
    }

    @Test
    void anEvaluationPassesOnlyWhenEveryCriterionPasses() {
        List<EvaluationCriterion> criteria = List.of(
                EvaluationCriterion.threshold("moves", "winners", Comparison.GE, 2, "d"),
                EvaluationCriterion.threshold("exact", "error", Comparison.LE, 1e-12, "d"),
                EvaluationCriterion.threshold("ior", "inhibited", Comparison.GT, 0, "d"));
        Evaluation ok = Evaluation.of("V", criteria, Map.of("winners", 3.0, "error", 0.0, "inhibited", 4.0));
        assertTrue(ok.passed());
        assertEquals(3, ok.count(Outcome.PASS));
        Evaluation bad = Evaluation.of("V", criteria, Map.of("winners", 1.0, "error", 0.0));
        assertFalse(bad.passed());
        assertEquals(List.of(Outcome.FAIL, Outcome.PASS, Outcome.MISSING),
                bad.results().stream().map(CriterionResult::outcome).toList());
    }

    @Test
    void theValidationCriteriaAgainstHandMadeMetrics() {
        ExperimentDesign v = ThesisDesigns.validation();
        Map<String, Double> good = Map.of(
                "validation.cyclesWithAllMaps.fraction", 1.0,
                "validation.salienceProductError.max", 0.0,
                "validation.initialAttentionalMap.deviationFromOne.max", 0.0,
                "validation.winners.distinctIndices", 5.0,
                "validation.ior.inhibitedCycles", 40.0);
        assertTrue(v.evaluate(good).passed());
        Map<String, Double> stuck = new java.util.HashMap<>(good);
        stuck.put("validation.winners.distinctIndices", 1.0); // attention never moved
        stuck.put("validation.cyclesWithAllMaps.fraction", 0.99);
        Evaluation e = v.evaluate(stuck);
        assertEquals(2, e.count(Outcome.FAIL));
        assertEquals(List.of("maps every cycle", "attention moves"), e.results().stream()
                .filter(r -> r.outcome() == Outcome.FAIL).map(r -> r.criterion().name()).toList());
    }
}
