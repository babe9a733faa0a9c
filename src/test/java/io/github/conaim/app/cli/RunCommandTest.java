package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.run.Checkpoint;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.study.Reproduction;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.ResultsStore;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RunCommandTest {

    @TempDir
    Path dir;

    /** Short episodes: a CLI run of a few episodes takes a fraction of a second. */
    static Path smallConfig(Path dir) throws IOException {
        Path f = dir.resolve("small.json");
        Files.writeString(f, "{\"maxActions\": 100, \"testMaxActions\": 50}");
        return f;
    }

    @Test
    void aRunLeavesACompleteFolderAndIsNotRunTwice() throws IOException {
        Path out = dir.resolve("results");
        String[] args = {"run", "EXP01", "--episodes", "3", "--test-runs", "1", "--out", out.toString(), "--no-progress",
            "--config", smallConfig(dir).toString()};
        CliRun r = CliRun.of(args);
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().startsWith("EXP01-sonar-nearest seed 1: "), r.out());
        assertTrue(r.out().contains("test action counts (mean of 1 test run): MOVE_FORWARD="), r.out());

        Path run = out.resolve("EXP01-sonar-nearest").resolve("seed-1");
        for (String f : new String[] {"summary.json", "config.json", "train.csv", "test.csv", "test-trajectory-0.csv"}) {
            assertTrue(Files.isRegularFile(run.resolve(f)), f);
        }
        RunResult stored = ResultsStore.read(run);
        assertEquals(3, stored.train().size());
        assertEquals(1, stored.test().size());
        assertTrue(stored.test().get(0).steps() <= 50);
        ExperimentConfig p = stored.config();
        assertEquals(3, p.episodes());
        assertEquals(100, p.protocol().maxActions());
        assertEquals(50, p.protocol().testMaxActions());
        // the final checkpoint holds the trained table
        assertEquals(3, Checkpoint.read(run.resolve(Reproduction.CHECKPOINT_DIR)).nextEpisode());

        CliRun again = CliRun.of(args);
        assertEquals(0, again.exit(), again.err());
        assertEquals("EXP01-sonar-nearest/seed-1: already complete in " + run + ", skipped", again.out().trim());

        args[3] = "4";
        CliRun other = CliRun.of(args);
        assertEquals(2, other.exit());
        assertEquals("conaim: " + run + ": holds a complete run made with other parameters (stored vs now: episodes: 3"
                + " vs 4); use another output folder, or remove this one to run again", other.err().trim());
    }

    @Test
    void theModeDefaultsToTheProfilesPickAndElseToTheExperimentsFirst() throws IOException {
        Path out = dir.resolve("r");
        CliRun r = CliRun.of("run", "exp2", "--seed", "3", "--episodes", "1", "--test-runs", "0", "--out",
                out.toString(), "--no-progress", "--config", smallConfig(dir).toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(ResultsStore.isComplete(out.resolve("EXP02-focus").resolve("seed-3")), "the task profile's pick");
        CliRun spec = CliRun.of("run", "exp2", "--seed", "3", "--episodes", "1", "--test-runs", "0", "--out",
                out.toString(), "--no-progress", "--config", smallConfig(dir).toString(), "--profile", "spec");
        assertEquals(0, spec.exit(), spec.err());
        assertTrue(ResultsStore.isComplete(out.resolve("EXP02-salience").resolve("seed-3")), "the experiment's first");
    }

    @Test
    void badArgumentsExitWith2AndSayWhy() throws IOException {
        String out = dir.resolve("never").toString();
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"alpha\": 0}");
        String[][] cases = {
            {"conaim: unknown mode 'sal'; known: salience, sonar, salience-sonar (the thesis's), focus, focus-winner-clearance, focus-salience, sonar-sectors, sonar-nearest, salient-clearance (beyond the thesis)", "run", "EXP02", "--mode", "sal"},
            {"conaim: EXP01 is not run with mode salience; its modes: sonar; the encoders beyond the thesis it can run: sonar-sectors, sonar-nearest", "run", "EXP01", "--mode", "salience"},
            {"conaim: unknown experiment 'EXP7'; known: EXP01, EXP02, EXP03, EXP04, EXP05, EXP06", "run", "EXP7"},
            {"conaim: --episodes must be positive, got 0", "run", "EXP01", "--episodes", "0"},
            {"conaim: --test-runs must not be negative, got -1", "run", "EXP01", "--test-runs", "-1"},
            {"conaim: --seed must not be negative, got -1", "run", "EXP01", "--seed", "-1"},
            {"conaim: " + bad + ": field 'alpha' must be in (0, 1], got 0.0", "run", "EXP01", "--config", bad.toString()},
            {"conaim: " + dir.resolve("none.json") + ": no such file", "run", "EXP01", "--config",
                dir.resolve("none.json").toString()},
        };
        for (String[] c : cases) {
            String[] args = new String[c.length + 2];
            System.arraycopy(c, 1, args, 0, c.length - 1);
            args[c.length - 1] = "--out";
            args[c.length] = out;
            args[c.length + 1] = "--no-progress";
            CliRun r = CliRun.of(args);
            assertEquals(2, r.exit(), String.join(" ", args) + ": " + r.err());
            assertEquals(c[0], r.err().trim(), String.join(" ", args));
        }
        CliRun missing = CliRun.of("run");
        assertEquals(2, missing.exit());
        assertTrue(missing.err().contains("Missing required parameter: 'EXPERIMENT'"), missing.err());
        assertTrue(Files.notExists(Path.of(out)), "nothing was run");
    }
}
