package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The small things: one line and the right exit code for each. */
class MinorPointsTest {

    @TempDir
    Path dir;

    private Path small() throws IOException {
        Path f = dir.resolve("small.json");
        Files.writeString(f, "{\"maxActions\": 20, \"testMaxActions\": 15, \"checkpointEvery\": 1}");
        return f;
    }

    @Test
    void aSweepReportWithoutTheStudysConfigurationsWritesWhatItCan() throws IOException {
        Path d = dir.resolve("d.json");
        Files.writeString(d, ProvenanceTest.DESIGN.formatted("partial", 2, "0", "-10"));
        Path report = dir.resolve("study.md");
        CliRun r = CliRun.of("sweep", d.toString(), "--out", dir.resolve("o").toString(), "--jobs", "1", "--report",
                report.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("wrote " + report + " (each setting's test results; not scored: the claims C1-C5"
                + " and the pick of the rule compare the study's four configurations, and the design lacks"
                + " EXP02-salience, EXP02-sonar, EXP02-salience-sonar)"), r.out());
        String md = Files.readString(report);
        assertTrue(md.contains("| EXP01-sonar | 1 | 1 |"), md);
    }

    @Test
    void anInterruptedCommandSaysHowToResume() {
        assertEquals("conaim: interrupted; the checkpoints are kept; resume with: scripts/conaim run EXP02 --seed 3"
                + " --out 'my results' --resume", Interruption.hint(new String[] {"run", "EXP02", "--seed", "3", "--out",
                    "my results"}));
        assertEquals("conaim: interrupted; the checkpoints are kept; resume with: scripts/conaim reproduce --resume",
                Interruption.hint(new String[] {"reproduce", "--resume"}));
        assertTrue(Interruption.hint(new String[] {"sweep", "d.json", "--out", "o"})
                .endsWith("resume with the same command: scripts/conaim sweep d.json --out o"));
        assertNull(Interruption.hint(new String[] {"sweep", "d.json", "--out", "o", "--status"}));
        assertNull(Interruption.hint(new String[] {"catalog"}));
        assertNull(Interruption.hint(new String[0]));
    }

    @Test
    void pathsTheFileSystemCannotHaveAreBadInput() throws IOException {
        CliRun tooLong = CliRun.of("run", "EXP01", "--episodes", "1", "--test-runs", "0", "--config", small().toString(),
                "--out", dir.resolve("x".repeat(300)).toString(), "--no-progress");
        assertEquals(2, tooLong.exit(), tooLong.err());
        assertFalse(tooLong.err().strip().contains("\n"), tooLong.err());
        Path loop = dir.resolve("loop");
        Files.createSymbolicLink(loop, loop);
        CliRun looped = CliRun.of("run", "EXP01", "--episodes", "1", "--test-runs", "0", "--config",
                small().toString(), "--out", loop.resolve("r").toString(), "--no-progress");
        assertEquals(2, looped.exit(), looped.err());
        assertFalse(looped.err().strip().contains("\n"), looped.err());
        if (Files.isDirectory(Path.of("/sys"))) {
            CliRun sys = CliRun.of("run", "EXP01", "--episodes", "1", "--test-runs", "0", "--config", small().toString(),
                    "--out", "/sys/conaim-results", "--no-progress");
            assertEquals(2, sys.exit(), sys.err());
            assertFalse(sys.err().strip().contains("\n"), sys.err());
            assertFalse(Files.exists(Path.of("/sys/conaim-results")));
        }
    }

    @Test
    void temporaryFilesAnInterruptedRunLeftAreCleanedAtTheNextStart() throws IOException {
        Path run = dir.resolve("o/EXP01-sonar-nearest/seed-1");
        Files.createDirectories(run.resolve("checkpoint"));
        Path t1 = Files.writeString(run.resolve(".train.csv8123.tmp"), "half");
        Path t2 = Files.writeString(run.resolve("checkpoint/.qtable-000001.bin77.tmp"), "half");
        Path mine = Files.writeString(run.resolve("notes.txt"), "mine");
        CliRun r = CliRun.of("run", "EXP01", "--episodes", "1", "--test-runs", "0", "--config", small().toString(),
                "--out", dir.resolve("o").toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        assertFalse(Files.exists(t1));
        assertFalse(Files.exists(t2));
        assertTrue(Files.exists(mine));
    }

    private static final String WALLS = "[{\"from\": [-3, -3], \"to\": [3, -3]}, {\"from\": [3, -3], \"to\": [3, 3]},"
            + " {\"from\": [3, 3], \"to\": [-3, 3]}, {\"from\": [-3, 3], \"to\": [-3, -3]}]";

    @Test
    void aRobotFixedOutsideTheArenaIsRefused() throws IOException {
        Path scene = dir.resolve("outside.json");
        Files.writeString(scene, "{\"name\": \"outside\", \"walls\": " + WALLS + ", \"robots\": [{\"name\":"
                + " \"attentive\", \"controller\": \"attentive\", \"pose\": [0, 0, 0]}, {\"name\": \"far\", \"controller\": \"braitenberg\","
                + " \"pose\": [40, 0, 0], \"fixed\": true}]}");
        CliRun r = CliRun.of("sense", scene.toString(), "--pose", "0,0,0");
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains("robot \"far\" is fixed at (40.0, 0.0), outside the arena"), r.err());
    }

    @Test
    void aSceneOfTooManyWallsIsRefusedBeforeItIsBuilt() throws IOException {
        StringBuilder walls = new StringBuilder(WALLS.substring(0, WALLS.length() - 1));
        for (int i = 0; i < 5000; i++) {
            walls.append(", {\"from\": [-2, ").append(i * 0.0001).append("], \"to\": [-1.9, ").append(i * 0.0001)
                    .append("]}");
        }
        Path scene = dir.resolve("walls.json");
        Files.writeString(scene, "{\"name\": \"walls\", \"walls\": " + walls + "], \"robots\": [{\"name\":"
                + " \"attentive\", \"controller\": \"attentive\"}]}");
        CliRun r = CliRun.of("sense", scene.toString(), "--pose", "0,0,0");
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains("$.walls: 5004 walls, more than the 4096 a scene may have"), r.err());
    }

    @Test
    void aValidateReportWhoseFiguresFolderIsAFileIsRefusedBeforeTheRun() throws IOException {
        Files.writeString(dir.resolve("X.csv"), "mine");
        CliRun r = CliRun.of("validate", "--seconds", "3600", "--out", dir.resolve("v").toString(), "--report",
                dir.resolve("X.csv.md").toString());
        assertEquals(2, r.exit(), r.err());
        assertFalse(r.out().contains("wrote"), r.out());
        assertTrue(r.err().contains("X.csv: is a file, expected a folder"), r.err());
        assertEquals("mine", Files.readString(dir.resolve("X.csv")));
    }

    @Test
    void aRunStoppedByCtrlCSaysHowToResume() throws Exception {
        Path out = dir.resolve("o");
        String jvm = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(jvm, "-cp", System.getProperty("java.class.path"),
                "io.github.conaim.app.cli.ConaimCli", "run", "EXP01", "--episodes", "100000", "--config",
                small().toString(), "--out", out.toString(), "--no-progress")
                .redirectErrorStream(false).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        try {
            Path marker = out.resolve("EXP01-sonar-nearest/seed-1/checkpoint/checkpoint.json");
            for (int i = 0; i < 1200 && !Files.exists(marker) && p.isAlive(); i++) {
                Thread.sleep(100); // a bounded wait for the run to be under way, not a measure of time
            }
            assertTrue(Files.exists(marker), "the run started");
            assertEquals(0, new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).start().waitFor());
            assertTrue(p.waitFor(120, java.util.concurrent.TimeUnit.SECONDS), "the run stopped");
            String err = new String(p.getErrorStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8).strip();
            assertEquals(130, p.exitValue(), err);
            assertTrue(err.endsWith("conaim: interrupted; the checkpoints are kept; resume with: scripts/conaim run EXP01"
                    + " --episodes 100000 --config " + small() + " --out " + out + " --no-progress --resume"), err);
        } finally {
            p.destroyForcibly();
        }
    }
}
