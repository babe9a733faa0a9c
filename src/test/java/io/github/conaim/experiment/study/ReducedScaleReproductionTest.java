package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The confirmatory study's findings at reduced scale ({@value #EPISODES} training episodes instead
 * of 1000, seeds 1–3, one test run of at most {@value #TEST_ACTIONS} actions, each run with its
 * untrained twin), scored by the study's own code ({@link ConfirmatoryAnalysis},
 * docs/study-2-protocol.md): under the {@code attentive} profile an agent over an attentional
 * encoder (EXP02, focus × winner clearance) beats its untrained twin on survival and area (C1,
 * confirmed on the held-out seeds 101–110) and covers at least three times its area, while under the
 * {@code thesis} profile the agent over the salience map does not (refuted there).
 */
class ReducedScaleReproductionTest {

    static final int EPISODES = 300;
    static final int TEST_ACTIONS = 1000;

    static final String DESIGN = """
            {"name": "%s-reduced", "profile": "%s", "base": {"episodes": %d, "testRuns": 2, "testMaxActions": %d},
             "configurations": ["%s"], "seeds": [1, 2, 3], "untrainedTwins": true,
             "factors": [{"name": "profile", "levels": {"%s": {}}}], "design": {"type": "full"}}
            """;

    static Path out;
    static ConfirmatoryAnalysis.Cell attentive;
    static ConfirmatoryAnalysis.Cell thesis;

    @BeforeAll
    static void run() throws Exception {
        out = Files.createTempDirectory("conaim-reduced");
        attentive = cell("attentive", new Configuration(Experiment.EXP02, StateMode.FOCUS_WINNER_CLEARANCE));
        thesis = cell("thesis", new Configuration(Experiment.EXP02, StateMode.SALIENCE));
    }

    private static ConfirmatoryAnalysis.Cell cell(String profile, Configuration c) throws InterruptedException {
        String text = DESIGN.formatted(profile, profile, EPISODES, TEST_ACTIONS, c.slug(), profile);
        Sweep sweep = new Sweep(SweepDesign.parse(text, profile + "-reduced"), out.resolve(profile));
        sweep.runAll(sweep.jobs(), 2, (j, ran, wall) -> { });
        return new ConfirmatoryAnalysis(sweep).results().get(0).cells().get(c);
    }

    @AfterAll
    static void clean() throws IOException {
        try (Stream<Path> files = Files.walk(out)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
        }
    }

    private static String numbers(ConfirmatoryAnalysis.Cell c) {
        return String.format(Locale.ROOT, "%s: survival %.1f (twin %.1f, p %.4f), area %.1f (twin %.1f, p %.4f),"
                + " forward share %.2f", c.configuration().slug(), Statistics.mean(c.trained().survival()),
                Statistics.mean(c.untrained().survival()), c.pSurvival(), Statistics.mean(c.trained().area()),
                Statistics.mean(c.untrained().area()), c.pArea(), Statistics.mean(c.trained().forwardShare()));
    }

    @Test
    void anAgentOverAnAttentionalEncoderBeatsItsUntrainedTwin() {
        assertTrue(attentive.c1(), numbers(attentive));
        assertTrue(attentive.areaRatio() >= ConfirmatoryAnalysis.AREA_TARGET, numbers(attentive));
    }

    @Test
    void theAgentOverTheSalienceMapDoesNot() {
        assertFalse(thesis.c1(), numbers(thesis));
    }
}
