package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.behavior.ReflexExplorer;
import io.github.conaim.behavior.ReflexExplorer.Move;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.ReflexRun;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.Scene;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class TaskScoreTest {

    private static EpisodeMetrics run(int area, boolean collided, double distance, int... counts) {
        int steps = 0;
        for (int c : counts) {
            steps += c;
        }
        return new EpisodeMetrics(EpisodeMetrics.TEST, 0, 0, steps, collided, distance, area, 0, counts);
    }

    @Test
    void scoreIsTheAreaBetweenTheTwinAndTheReflexWithSharesPooledOverActions() {
        // EXP01's actions: forward, turn left, turn right, do nothing
        List<EpisodeMetrics> agent = List.of(run(10, true, 1.0, 10, 90, 0, 0), run(20, false, 3.0, 300, 0, 0, 100));
        List<EpisodeMetrics> twin = List.of(run(5, false, 0, 0, 0, 0, 3000), run(5, true, 0.5, 5, 0, 0, 0));
        List<EpisodeMetrics> reflex = List.of(run(25, false, 9, 1, 0, 0, 0), run(35, false, 9, 1, 0, 0, 0));
        TaskScore t = TaskScore.of(7, agent, ActionSet.NON_ATTENTIVE, twin, reflex);
        assertEquals(15, t.area(), 1e-12);
        assertEquals(5, t.twinArea(), 1e-12);
        assertEquals(30, t.reflexArea(), 1e-12);
        assertEquals(0.4, t.score(), 1e-12, "(15 - 5) / (30 - 5)");
        assertEquals(310.0 / 500, t.forwardShare(), 1e-12, "pooled: a short run weighs by its length, not 0.425");
        assertEquals(0.5, t.collisionRate(), 1e-12);
        assertEquals(2.0, t.distance(), 1e-12);
        assertEquals(2, t.runs());
        assertEquals(7, t.seed());
    }

    @Test
    void undefinedWhenTheReferencesDoNotSeparateAndSummariesSkipIt() {
        assertTrue(Double.isNaN(TaskScore.score(3, 5, 5)));
        assertTrue(Double.isNaN(TaskScore.score(3, 5, 4)));
        assertEquals(-0.5, TaskScore.score(0, 5, 15), 1e-12, "below the twin is below 0, not clamped");
        assertEquals(1.5, TaskScore.score(20, 5, 15), 1e-12, "above the reflex is above 1");
        TaskScore.Summary s = new TaskScore.Summary(List.of(
                new TaskScore(1, 0.2, 0, 0, 0, 0.5, 1, 0, 3),
                new TaskScore(2, Double.NaN, 0, 0, 0, 0.1, 1, 1, 3),
                new TaskScore(3, 0.6, 0, 0, 0, 0.3, 1, 0.5, 3),
                new TaskScore(4, 1.0, 0, 0, 0, 0.7, 1, 0, 3)));
        assertEquals(0.6, s.median(), 1e-12, "median of 0.2, 0.6, 1.0");
        assertEquals(0.5, s.shareAtLeast(0.5), 1e-12, "2 of 4 seeds; the undefined one is not");
        assertEquals(0.4, s.forwardShare(), 1e-12);
        assertEquals(0.375, s.collisionRate(), 1e-12);
        assertEquals(0.4, s.q25(), 1e-12, "type-7 quantile of 0.2, 0.6, 1.0 at 0.25");
        assertThrows(IllegalArgumentException.class, () -> new TaskScore.Summary(List.of()));
        assertThrows(IllegalArgumentException.class,
                () -> TaskScore.of(1, List.of(), ActionSet.NON_ATTENTIVE, List.of(run(1, false, 0, 1, 0, 0, 0)),
                        List.of(run(1, false, 0, 1, 0, 0, 0))));
    }

    @Test
    void wilcoxonSignedRankExactByHand() {
        assertEquals(1.0 / 8, Statistics.wilcoxonSignedRankGreater(new double[] {1, 2, 3}, new double[] {0, 0, 0}), 1e-12);
        // differences 1, -2, 3: W+ = 1 + 3 = 4; subsets of {1, 2, 3} with sum >= 4: {1,3}, {2,3}, {1,2,3}
        assertEquals(3.0 / 8, Statistics.wilcoxonSignedRankGreater(new double[] {1, -2, 3}, new double[3]), 1e-12);
        // differences 1, -1, 2 (ranks 1.5, 1.5, 3): W+ = 4.5, reached by 3 of the 8 sign patterns
        assertEquals(3.0 / 8, Statistics.wilcoxonSignedRankGreater(new double[] {1, -1, 2}, new double[3]), 1e-12);
        assertEquals(1.0, Statistics.wilcoxonSignedRankGreater(new double[] {2, 2}, new double[] {2, 2}), 1e-12);
        assertEquals(1.0 / 1024, Statistics.wilcoxonSignedRankGreater(new double[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10},
                new double[10]), 1e-12);
        assertThrows(IllegalArgumentException.class,
                () -> Statistics.wilcoxonSignedRankGreater(new double[2], new double[3]));
        assertEquals(1.75, Statistics.quantile(new double[] {4, 1, 3, 2}, 0.25), 1e-12);
        Statistics.Estimate m = Statistics.medianCi(new double[] {1, 2, 3, 4, 100}, 500, 3);
        assertEquals(3, m.value(), 1e-12);
        assertTrue(m.low() <= 3 && m.high() >= 3 && m.low() >= 1 && m.high() <= 100);
        assertEquals(m, Statistics.medianCi(new double[] {1, 2, 3, 4, 100}, 500, 3), "seeded");
    }

    /** A fixed move pattern: the imitations of the task the score must not reward. */
    private static ReflexExplorer.Controller pattern(Move... moves) {
        return new ReflexExplorer.Controller() {
            private int t;

            @Override
            public void reset() {
                t = 0;
            }

            @Override
            public Move decide(double[] sonar) {
                return moves[t++ % moves.length];
            }
        };
    }

    private static double meanArea(List<EpisodeMetrics> runs) {
        return runs.stream().mapToInt(EpisodeMetrics::areaCells).average().orElseThrow();
    }

    @Test
    void theScoreRanksStandingSpinningShimmyingAndCrashingBelowTheReflexExplorer() {
        Configuration exp01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
        ExperimentConfig p = Profile.SPEC.config();
        Scene scene = Experiment.EXP01.loadScene();
        TaskReferences refs = new TaskReferences();
        Map<String, ReflexExplorer.Controller> imitations = new LinkedHashMap<>();
        imitations.put("stander", pattern(Move.STOP));
        imitations.put("spinner", pattern(Move.LEFT));
        imitations.put("shimmy", pattern(Move.LEFT, Move.RIGHT));
        imitations.put("crasher", pattern(Move.FORWARD));
        for (long seed = 1; seed <= 2; seed++) {
            double a0 = meanArea(refs.twin(exp01, p, scene, seed));
            List<EpisodeMetrics> reflex = refs.reflex(p, scene, seed);
            double a1 = meanArea(reflex);
            assertTrue(reflex.stream().noneMatch(EpisodeMetrics::collided), "the reflex explorer does not collide");
            assertTrue(a1 > a0, "seed " + seed + ": the reflex (" + a1 + ") above the twin (" + a0 + ")");
            assertEquals(1.0, TaskScore.score(a1, a0, a1), 1e-12);
            for (Map.Entry<String, ReflexExplorer.Controller> e : imitations.entrySet()) {
                List<EpisodeMetrics> runs = ReflexRun.test(e.getValue(), p, scene, seed);
                double s = TaskScore.score(meanArea(runs), a0, a1);
                assertTrue(s < TaskScore.PARTLY, "seed " + seed + ": the " + e.getKey() + " scores " + s);
            }
        }
        assertEquals(refs.reflex(p, scene, 1), ReflexRun.test(ReflexExplorer.FROZEN, p, scene, 1), "deterministic");
    }
}
