package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The calibrated profile at reduced scale: the learning study's four configurations (EXP01-sonar,
 * EXP02 in its three modes), seeds 1–3, {@value #EPISODES} training episodes, the profile's own
 * test protocol, each run with its untrained twin, scored by the study's own code
 * ({@link StudyAnalysis}, docs/study-protocol.md). It asserts what the study found for this
 * profile's setting and what holds at this scale, and that the claims the study refuted stay
 * refuted.
 */
class ReducedScaleReproductionTest {

    static final int EPISODES = 60;

    static final String DESIGN = """
            {"name": "calibrated-reduced", "profile": "calibrated", "base": {"episodes": %d},
             "configurations": ["EXP01-sonar", "EXP02-salience", "EXP02-sonar", "EXP02-salience-sonar"],
             "seeds": [1, 2, 3], "untrainedTwins": true,
             "factors": [{"name": "profile", "levels": {"calibrated": {}}}], "design": {"type": "full"}}
            """.formatted(EPISODES);

    static Path out;
    static StudyAnalysis.SettingResult result;

    @BeforeAll
    static void run() throws Exception {
        out = Files.createTempDirectory("conaim-calibrated");
        Sweep sweep = new Sweep(SweepDesign.parse(DESIGN, "calibrated-reduced"), out);
        sweep.runAll(sweep.jobs(), 2, (j, ran, wall) -> { });
        result = new StudyAnalysis(sweep).results().get(0);
    }

    @AfterAll
    static void clean() throws IOException {
        try (Stream<Path> files = Files.walk(out)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
        }
    }

    private static String numbers() {
        StringBuilder b = new StringBuilder(result.claims().toString()).append(", C5 ").append(result.c5());
        result.trained().forEach((c, s) -> b.append(String.format(java.util.Locale.ROOT,
                "; %s survival %.1f (untrained %.1f) reward %.1f count %.1f", c.slug(), Statistics.mean(s.survival()),
                Statistics.mean(result.untrained().get(c).survival()), Statistics.mean(s.reward()),
                s.meanThesisCount())));
        return b.toString();
    }

    @Test
    void salienceSpaceRewardIsAtLeastFourFifthsOfSonarSpaceReward() {
        // C3, which the study found for this setting at 1000 episodes, holds at this scale too
        assertTrue(result.claims().get("C3"), numbers());
        double ratio = Statistics.mean(result.trained().get(StudyAnalysis.SALIENCE).reward())
                / Statistics.mean(result.trained().get(StudyAnalysis.SONAR).reward());
        assertTrue(ratio >= 0.8, "ratio " + ratio + "; " + numbers());
    }

    @Test
    void theClaimsTheStudyRefutedStayRefuted() {
        // C1 (every trained agent beats its untrained twin) and C2 (the salience mode rotates most) hold in
        // none of the study's 256 settings; this profile's setting held neither C4 at 1000 episodes
        assertFalse(result.claims().get("C1"), numbers());
        assertFalse(result.claims().get("C2"), numbers());
        assertFalse(result.claims().get("C4"), numbers());
    }

    @Test
    void everyRunHasItsUntrainedTwinTestedTheSameWay() {
        for (StudyAnalysis.Scores s : result.untrained().values()) {
            assertEquals(9, s.survival().length, "3 seeds x 3 test runs");
            assertEquals(0, s.trainGain().length, "an untrained twin trains nothing");
        }
        for (StudyAnalysis.Scores s : result.trained().values()) {
            assertEquals(9, s.survival().length);
            assertEquals(3, s.trainGain().length, "one training curve per seed");
        }
    }
}
