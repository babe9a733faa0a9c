package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.run.MetricsCsv;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Designs are expanded as declared, and a sweep runs each distinct training once and resumes. */
class SweepTest {

    static final String MINI = """
            {"name": "mini", "base": {"episodes": 3, "maxActions": 30, "testRuns": 2, "testMaxActions": 25},
             "configurations": ["EXP01-sonar", "EXP02-sonar"], "seeds": [1], "untrainedTwins": true,
             "factors": [
               {"name": "collision", "levels": {"0": {"rewardCollision": 0}, "-10": {"rewardCollision": -10}}},
               {"name": "turns", "levels": {"spec": {}, "inplace": {"turnLeftWheels": [-4, 4], "turnRightWheels": [4, -4]}}},
               {"name": "latch", "levels": {"sel": {}, "every": {"rotateLatch": "EVERY_CYCLE"}}}],
             "design": {"type": "fractional", "generators": {"latch": ["collision", "turns"]}},
             "testFactors": [{"name": "eps", "levels": {"0": {}, "0.05": {"testEpsilon": 0.05}}}]}
            """;

    @Test
    void theStudyDesignIsAResolutionFiveHalfOfAQuarter() throws IOException {
        SweepDesign d = SweepDesign.load(Path.of("docs", "study", "design.json"));
        assertEquals(64, d.settings().size());
        assertEquals(4, d.tests().size());
        assertEquals(8, d.factors().size());
        // every level appears in half the settings, and the generated factors follow their generators
        for (SweepDesign.Factor f : d.factors()) {
            long second = d.settings().stream().filter(s -> s.levels().get(f.name()).equals(f.levelNames().get(1)))
                    .count();
            assertEquals(32, second, f.name());
        }
        for (SweepDesign.Setting s : d.settings()) {
            assertEquals(sign(d, s, "learner") * sign(d, s, "turns") * sign(d, s, "rotateLimit") * sign(d, s, "latch"),
                    sign(d, s, "salienceScaling"), s.id());
            assertEquals(sign(d, s, "learner") * sign(d, s, "turns") * sign(d, s, "collision") * sign(d, s, "cycle"),
                    sign(d, s, "eMeaning"), s.id());
        }
        // every pair of factors is balanced: each of the four level pairs in 16 settings
        for (SweepDesign.Factor a : d.factors()) {
            for (SweepDesign.Factor b : d.factors()) {
                if (a != b) {
                    long both = d.settings().stream().filter(s -> sign(d, s, a.name()) > 0 && sign(d, s, b.name()) > 0)
                            .count();
                    assertEquals(16, both, a.name() + " x " + b.name());
                }
            }
        }
        ExperimentConfig p = d.params(d.settings().get(63), d.tests().get(3));
        assertEquals(-10.0, p.rewards().collision());
        assertEquals(200, p.protocol().cyclePeriodMs());
        assertEquals(0.05, p.learner().exploration().testEpsilon());
        assertTrue(p.protocol().testLearning());
    }

    private static int sign(SweepDesign d, SweepDesign.Setting s, String factor) {
        SweepDesign.Factor f = d.factors().stream().filter(x -> x.name().equals(factor)).findFirst().orElseThrow();
        return f.levelNames().indexOf(s.levels().get(factor)) == 0 ? -1 : 1;
    }

    @Test
    void aSweepTrainsEachDistinctAgentOnceAndRerunsNothing(@TempDir Path out) throws Exception {
        SweepDesign d = SweepDesign.parse(MINI, "mini");
        assertEquals(4, d.settings().size());
        Sweep sweep = new Sweep(d, out);
        // EXP01 reads collision and turns (4 agents), EXP02-sonar reads collision and latch (4): 8 per seed
        assertEquals(8, sweep.jobs().size());
        for (Sweep.TrainingJob j : sweep.jobs()) {
            assertEquals(2, j.targets().size(), "two test variants of one setting: " + j);
        }
        sweep.runAll(sweep.jobs(), 2, (j, ran, wall) -> { });
        Map<Path, byte[]> first = snapshot(out.resolve("runs"));
        // 4 settings × 2 variants × 2 configurations = 16 folders of 7 files (config, identity, summary, train,
        // test, 2 trajectories), and the attentive EXP02-sonar's 8 also hold their attention trace
        assertEquals(16 * 7 + 8, first.size());
        for (Sweep.TrainingJob j : sweep.jobs()) {
            assertTrue(sweep.isComplete(j));
            assertEquals(0, sweep.run(j), "complete jobs make no run");
        }
        // the same sweep on one thread, into another folder, is byte-identical
        Path again = Files.createTempDirectory(out.getParent(), "again");
        Sweep other = new Sweep(d, again);
        other.runAll(other.jobs(), 1, (j, ran, wall) -> { });
        Map<Path, byte[]> second = snapshot(again.resolve("runs"));
        assertEquals(first.keySet(), second.keySet());
        for (Path p : first.keySet()) {
            if (!p.getFileName().toString().equals(ResultsStore.SUMMARY)) {
                assertTrue(java.util.Arrays.equals(first.get(p), second.get(p)), p.toString());
            }
        }
        // the untrained twin trains nothing
        MetricsCsv.Table twin = MetricsCsv.read(sweep.untrainedDir("t0-p0", StudyAnalysis.EXP01, 1)
                .resolve(ResultsStore.TRAIN));
        assertEquals(0, twin.rows().size());
    }

    private static Map<Path, byte[]> snapshot(Path root) throws IOException {
        Map<Path, byte[]> m = new HashMap<>();
        try (Stream<Path> s = Files.walk(root)) {
            for (Path p : s.filter(Files::isRegularFile).toList()) {
                m.put(root.relativize(p), Files.readAllBytes(p));
            }
        }
        return m;
    }

    @Test
    void badDesignsNameTheirFieldAndValue() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SweepDesign.parse(
                MINI.replace("\"rotateLatch\": \"EVERY_CYCLE\"", "\"rotateLatch\": \"SOMETIMES\""), "d.json"));
        assertTrue(e.getMessage().startsWith("d.json"), e.getMessage());
        assertTrue(e.getMessage().contains("rotateLatch") && e.getMessage().contains("SOMETIMES"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> SweepDesign.parse(
                MINI.replace("{\"testEpsilon\": 0.05}", "{\"rewardCollision\": 1}"), "d.json"));
        assertTrue(e.getMessage().contains("a test factor may set only"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> SweepDesign.parse(
                MINI.replace("[\"collision\", \"turns\"]", "[\"collision\", \"latch\"]"), "d.json"));
        assertTrue(e.getMessage().contains("is not a base factor"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> SweepDesign.parse("{\"seeds\": [1]}", "d.json"));
        assertEquals("d.json: field 'configurations' is missing", e.getMessage());
    }
}
