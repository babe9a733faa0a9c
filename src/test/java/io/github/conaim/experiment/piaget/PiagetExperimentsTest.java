package io.github.conaim.experiment.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.agent.AgentSpec;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Reduced-scale runs of the Piagetian experiments showing the substages' difference:
 * substage 2 (learned) looks at a touch or a sound better than substage 1 (random), and an object
 * is kept in view at slow and medium speeds but not when it is fast.
 */
class PiagetExperimentsTest {

    private static PiagetRun.Output run(PiagetExperiment e, String condition, int train, int test) {
        PiagetExperiment.Condition c = e.conditions().stream().filter(x -> x.id().equals(condition)).findFirst()
                .orElseThrow();
        return new PiagetRun(e, c, e.defaults(true).withEpisodes(train, test), 1).run();
    }

    @Test
    void eachKindsEpsilonIsItsSpecs() {
        PiagetExperiment e = PiagetExperiment.TOUCH;
        PiagetParameters p = e.defaults(false);
        assertEquals(AgentSpec.Exploration.THESIS.epsilonStart(), p.epsilonStart());
        assertEquals(new AgentSpec.Exploration(p.epsilonStart(), 0.0, 0.0),
                PiagetAgent.spec(e.latch(), p, PiagetAgent.Kind.LEARNED).learner().exploration());
        assertEquals(new AgentSpec.Exploration(p.epsilonStart(), 0.0, 0.0),
                PiagetAgent.spec(e.latch(), p, PiagetAgent.Kind.REFLEX).learner().exploration());
        assertEquals(new AgentSpec.Exploration(p.epsilonStart(), 0.0, 1.0),
                PiagetAgent.spec(e.latch(), p, PiagetAgent.Kind.RANDOM).learner().exploration(), "random moves");
    }

    @Test
    void theParametersHoldTheSpecsLearnerAndAreStoredFlat(@TempDir Path dir) throws IOException {
        PiagetParameters p = PiagetExperiment.TOUCH.defaults(true);
        assertEquals(AgentSpec.Learner.THESIS, p.learner());
        assertEquals(PiagetParameters.of(60, 5, p.episodeCycles(), 0.95, 0.5, 0.9, 5, 0.2, 100), p);
        Path f = PiagetResults.write(dir, run(PiagetExperiment.TOUCH, "touch", 2, 1));
        String text = Files.readString(f);
        assertTrue(text.contains("""
                  "params" : {
                    "trainEpisodes" : 2,
                    "testEpisodes" : 1,
                    "episodeCycles" : %d,
                    "epsilonStart" : 0.95,
                    "alpha" : 0.5,
                    "gamma" : 0.9,
                    "tau" : 5,
                    "lambda" : 0.2,
                    "cyclePeriodMs" : 100
                  },
                """.formatted(p.episodeCycles())), text);
        assertEquals(List.of(p.withEpisodes(2, 1)), PiagetResults.readAll(dir).stream().map(PiagetRun.Output::params)
                .toList());
        assertThrows(IllegalArgumentException.class, () -> PiagetParameters.of(1, 1, 1, 0.95, 0.0, 0.9, 5, 0.2, 100));
    }

    @Test
    void aTouchedRobotLearnsToLookAtTheTouchBetterThanARandomOne() {
        PiagetRun.Output o = run(PiagetExperiment.TOUCH, "touch", 200, 10);
        // a random heading is 90° off on average; the reflex turns towards the touched side
        assertTrue(o.random() > 60, "random agent: " + o.random());
        assertTrue(o.reflex() < o.random(), "reflex " + o.reflex() + " vs random " + o.random());
        assertTrue(o.learned() < o.random(), "learned " + o.learned() + " vs random " + o.random());
        assertEquals(200, o.train().size());
        assertEquals(10, o.learnedTest().size());
    }

    @Test
    void aRobotLearnsToLookAtABeepBetterThanARandomOne() {
        PiagetRun.Output o = run(PiagetExperiment.SOUND, "sound", 200, 10);
        assertTrue(o.random() > 60, "random agent: " + o.random());
        assertTrue(o.learned() < o.random(), "learned " + o.learned() + " vs random " + o.random());
    }

    @Test
    void slowAndMediumObjectsAreTrackedAndTheFastOneIsNot() {
        Map<String, PiagetRun.Output> r = new HashMap<>();
        for (String c : new String[] {"s1-slow", "s1-fast", "s2-medium"}) {
            r.put(c, run(PiagetExperiment.TRACK, c, 150, 5));
        }
        double slow = r.get("s1-slow").learned();
        double fast = r.get("s1-fast").learned();
        double medium = r.get("s2-medium").learned();
        assertTrue(slow > fast, "slow " + slow + " vs fast " + fast);
        assertTrue(medium > fast, "medium " + medium + " vs fast " + fast);
        // the mechanism: at 3 rad/s the object outruns the 2 rad/s turning limit, at 0.6 rad/s it does not
        assertTrue(r.get("s1-fast").reflex() < 0.2, "reflex, fast: " + r.get("s1-fast").reflex());
        assertTrue(r.get("s2-medium").reflex() > 0.8, "reflex, medium: " + r.get("s2-medium").reflex());
        assertTrue(fast < 0.2, "learned, fast: " + fast);
    }

    @Test
    void theSameSeedGivesTheSameRun() {
        PiagetRun.Output a = run(PiagetExperiment.TOUCH, "touch", 5, 2);
        PiagetRun.Output b = run(PiagetExperiment.TOUCH, "touch", 5, 2);
        assertEquals(a, b);
    }

    @Test
    void aPiagetianExperimentOfOnesOwnIsAValueThatRuns() {
        PiagetExperiment slow = new PiagetExperiment("SLOW_TRACK", "fraction of time the slow ball is in view",
                PiagetExperiment.Measure.OBJECT_IN_VIEW, List.of(PiagetExperiment.TRACK.conditions().get(0)),
                io.github.conaim.attention.pioneer.TouchHearingAttention.Options.OFF,
                io.github.conaim.behavior.TargetLatch.EVERY_CYCLE, 40, 8, 4);
        PiagetRun.Output o = new PiagetRun(slow, slow.conditions().get(0), slow.defaults(true).withEpisodes(4, 2), 1)
                .run();
        assertEquals(slow, o.experiment());
        assertEquals(2, o.learnedTest().size());
        for (double v : new double[] {o.random(), o.reflex(), o.learned()}) {
            assertTrue(v >= 0 && v <= 1, "a fraction in view: " + v);
        }
        assertFalse(slow.headingError());
        assertEquals(4, slow.defaults(true).trainEpisodes());
        assertEquals(8, slow.defaults(false).trainEpisodes());
        List<PiagetExperiment> sorted = new java.util.ArrayList<>(List.of(slow, PiagetExperiment.TRACK,
                PiagetExperiment.TOUCH, PiagetExperiment.SOUND));
        java.util.Collections.sort(sorted);
        assertEquals(List.of(PiagetExperiment.TOUCH, PiagetExperiment.SOUND, PiagetExperiment.TRACK, slow), sorted,
                "the thesis's in their order, then one's own");
        assertThrows(IllegalArgumentException.class, () -> new PiagetExperiment("bad name", "m",
                PiagetExperiment.Measure.OBJECT_IN_VIEW, List.of(PiagetExperiment.TRACK.conditions().get(0)),
                io.github.conaim.attention.pioneer.TouchHearingAttention.Options.OFF,
                io.github.conaim.behavior.TargetLatch.EVERY_CYCLE, 40, 8, 4));
        assertThrows(IllegalArgumentException.class, () -> new PiagetExperiment("NONE", "m",
                PiagetExperiment.Measure.OBJECT_IN_VIEW, List.of(),
                io.github.conaim.attention.pioneer.TouchHearingAttention.Options.OFF,
                io.github.conaim.behavior.TargetLatch.EVERY_CYCLE, 40, 8, 4));
    }
}
