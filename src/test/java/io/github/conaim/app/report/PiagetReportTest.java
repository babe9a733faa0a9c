package io.github.conaim.app.report;

import io.github.conaim.experiment.piaget.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.piaget.design.DesignRegistry;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The report of the Piagetian runs: numbers from the runs, criteria evaluated on them. */
class PiagetReportTest {

    private static PiagetRun.Output touch(long seed, double random, double learned) {
        PiagetParameters p = PiagetExperiment.TOUCH.defaults(true).withEpisodes(4, 2);
        return new PiagetRun.Output(PiagetExperiment.TOUCH, "touch", seed, p, random, learned, 40.0,
                List.of(random, random), List.of(learned, learned), List.of(90.0, 80.0, 70.0, 60.0), 1000);
    }

    @Test
    void meansAndStandardDeviationsAreOverSeedsAndTheCriteriaUseTheMeans() {
        // random 80 and 90: mean 85, sample std 7.071; learned 50 and 70: mean 60, std 14.142
        List<PiagetRun.Output> runs = List.of(touch(1, 80, 50), touch(2, 90, 70));
        Map<String, Double> m = PiagetReport.measured(PiagetExperiment.TOUCH, runs);
        assertEquals(85.0, m.get("touch.headingError.random"), 1e-12);
        assertEquals(60.0, m.get("touch.headingError.learned"), 1e-12);
        String md = PiagetReport.markdown(runs, "somewhere", DesignRegistry.declared());
        assertTrue(md.contains("| 2 | 85.0 ± 7.1 | 40.0 ± 0.0 | 60.0 ± 14.1 |"), md);
        assertTrue(md.contains("- touch, seed 2: 90.0 / 40.0 / 70.0 (1000 cycles)"), md);
        assertTrue(md.contains("**PASS** substage 2 looks at the source"), md);
        assertTrue(md.contains("**PASS** substage 1 does not identify the source"), md);
        // training by tenths of 4 episodes: tenths 3, 5, 8 and 10 hold one episode each
        assertTrue(md.contains("| touch | - | - | 90.0 | - | 80.0 | - | - | 70.0 | - | 60.0 |"), md);
    }

    @Test
    void aLearnerWorseThanRandomFails() {
        String md = PiagetReport.markdown(List.of(touch(1, 70, 75)), "x", DesignRegistry.declared());
        assertTrue(md.contains("**FAIL** substage 2 looks at the source"), md);
    }

    @Test
    void resultsRoundTripThroughTheStore(@TempDir Path dir) throws Exception {
        PiagetRun.Output o = touch(3, 80, Double.NaN);
        Path f = PiagetResults.write(dir, o);
        assertEquals(dir.resolve("TOUCH").resolve("touch-seed-3.json"), f);
        List<PiagetRun.Output> back = PiagetResults.readAll(dir);
        assertEquals(1, back.size());
        assertEquals(o.random(), back.get(0).random());
        assertTrue(Double.isNaN(back.get(0).learned()));
        Files.writeString(dir.resolve("TOUCH").resolve("junk.json"), "{\"x\": 1}");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> PiagetResults.readAll(dir));
        assertTrue(e.getMessage().startsWith(dir.resolve("TOUCH").resolve("junk.json") + ": not a Piagetian run"),
                e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> PiagetResults.readAll(dir.resolve("none")));
    }
}
