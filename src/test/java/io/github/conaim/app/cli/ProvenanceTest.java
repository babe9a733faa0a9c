package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Comparator;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Results know what made them, and inputs are sized before they are read: a checkpoint moved to
 * another run's folder, a sweep over a folder of other parameters, oversized and special input
 * files, each refused with exit 2 and one line naming the file and the field.
 */
class ProvenanceTest {

    @TempDir
    Path dir;

    static final String DESIGN = """
            {"name": "%s", "base": {"episodes": %d, "maxActions": 20, "testRuns": 1, "testMaxActions": 15},
             "configurations": ["EXP01-sonar"], "seeds": [1],
             "factors": [{"name": "collision", "levels": {"a": {"rewardCollision": %s}, "b": {"rewardCollision": %s}}}]}
            """;

    private Path small() throws IOException {
        Path f = dir.resolve("small.json");
        Files.writeString(f, "{\"maxActions\": 20, \"testMaxActions\": 15, \"checkpointEvery\": 1}");
        return f;
    }

    private static void assertOneLine(CliRun r, String... parts) {
        assertEquals(2, r.exit(), r.err() + r.out());
        String e = r.err().strip();
        assertFalse(e.contains("\n"), e);
        assertFalse(e.matches("(?s).*(Exception|Error\\b|\\bat io\\.).*"), e);
        for (String p : parts) {
            assertTrue(e.contains(p), "'" + p + "' in: " + e);
        }
    }

    private static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : s.sorted(Comparator.naturalOrder()).toList()) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(p, t);
                }
            }
        }
    }

    @Test
    void aCheckpointMovedToAnotherSeedsOrModesFolderIsNotResumed() throws IOException {
        Path out = dir.resolve("r");
        CliRun first = CliRun.of("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2", "--test-runs",
                "0", "--config", small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(0, first.exit(), first.err());
        Path cp = out.resolve("EXP02-salience/seed-3/checkpoint");
        copyTree(cp, out.resolve("EXP02-salience/seed-4/checkpoint"));
        CliRun seed = CliRun.of("run", "EXP02", "--mode", "salience", "--seed", "4", "--episodes", "2", "--test-runs",
                "0", "--config", small().toString(), "--out", out.toString(), "--no-progress", "--resume");
        assertOneLine(seed, "EXP02-salience/seed-4/checkpoint: the checkpoint belongs to another run (field 'seed':"
                + " checkpoint 3, this run 4)");
        assertFalse(Files.exists(out.resolve("EXP02-salience/seed-4/summary.json")));

        copyTree(cp, out.resolve("EXP02-sonar/seed-3/checkpoint"));
        CliRun mode = CliRun.of("run", "EXP02", "--mode", "sonar", "--seed", "3", "--episodes", "2", "--test-runs",
                "0", "--config", small().toString(), "--out", out.toString(), "--no-progress", "--resume");
        assertOneLine(mode, "(field 'configuration': checkpoint EXP02-salience, this run EXP02-sonar)");
    }

    @Test
    void aSweepDoesNotReuseRunsOfOtherParameters() throws IOException {
        Path out = dir.resolve("sweep");
        Path d1 = dir.resolve("d1.json");
        Files.writeString(d1, DESIGN.formatted("first", 2, "0", "-10"));
        CliRun a = CliRun.of("sweep", d1.toString(), "--out", out.toString(), "--jobs", "1");
        assertEquals(0, a.exit(), a.err());
        String design = Files.readString(out.resolve("design.json"));

        Path d2 = dir.resolve("d2.json");
        Files.writeString(d2, DESIGN.formatted("second", 4, "-50", "50"));
        CliRun b = CliRun.of("sweep", d2.toString(), "--out", out.toString(), "--jobs", "1");
        assertOneLine(b, "holds a complete run made with other parameters", "episodes: 2 vs 4");
        assertEquals(design, Files.readString(out.resolve("design.json")), "nothing was written");
        CliRun status = CliRun.of("sweep", d2.toString(), "--out", out.toString(), "--status");
        assertOneLine(status, "episodes: 2 vs 4");
        // the same design again is complete
        CliRun again = CliRun.of("sweep", d1.toString(), "--out", out.toString(), "--status");
        assertEquals(0, again.exit(), again.err());
        assertTrue(again.out().contains("2 of 2 training jobs complete"), again.out());
    }

    @Test
    void aJobListedTwiceRunsOnce() throws IOException {
        Path out = dir.resolve("sweep");
        Path d = dir.resolve("d.json");
        Files.writeString(d, DESIGN.formatted("twice", 2, "0", "-10"));
        CliRun r = CliRun.of("sweep", d.toString(), "--out", out.toString(), "--job", "0,0", "--jobs", "2");
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("1/1 job 0"), r.out());
        assertTrue(r.out().contains(": 1 job in"), r.out());
    }

    @Test
    void oversizedDeepAndOverflowingDesignsAreRefusedUpFront() throws IOException {
        StringBuilder factors = new StringBuilder();
        for (int i = 0; i < 64; i++) {
            factors.append(i > 0 ? "," : "").append("{\"name\": \"f").append(i)
                    .append("\", \"levels\": {\"a\": {}, \"b\": {}}}");
        }
        Path big = dir.resolve("big.json");
        Files.writeString(big, "{\"configurations\": [\"EXP01\"], \"seeds\": [1], \"factors\": [" + factors + "]}");
        assertOneLine(CliRun.of("sweep", big.toString(), "--out", dir.resolve("o").toString(), "--status"),
                big + ": the design has more than 9.2e18 settings", "runs, more than the 100000 a sweep may have");
        Path wide = dir.resolve("wide.json");
        Files.writeString(wide, "{\"configurations\": [\"EXP01\"], \"seeds\": [1], \"factors\": ["
                + factors.substring(0, factors.indexOf("{\"name\": \"f24\"") - 1) + "]}");
        assertOneLine(CliRun.of("sweep", wide.toString(), "--out", dir.resolve("o").toString(), "--status"),
                "the design has 16777216 settings");
        Path deep = dir.resolve("deep.json");
        Files.writeString(deep, "[".repeat(1500) + "]".repeat(1500));
        assertOneLine(CliRun.of("sweep", deep.toString(), "--out", dir.resolve("o").toString(), "--status"),
                deep + ": not valid JSON", "nesting depth");
        assertFalse(Files.exists(dir.resolve("o")));
    }

    @Test
    void manySeedsAreCheckedForDuplicatesInLinearTime() throws IOException {
        StringBuilder seeds = new StringBuilder();
        for (int i = 0; i < 200_000; i++) {
            seeds.append(i > 0 ? "," : "").append(i);
        }
        Path d = dir.resolve("seeds.json");
        Files.writeString(d, "{\"configurations\": [\"EXP01\"], \"seeds\": [" + seeds + ",7], \"factors\": [{\"name\":"
                + " \"f\", \"levels\": {\"a\": {}}}]}");
        assertOneLine(CliRun.of("sweep", d.toString(), "--out", dir.resolve("o").toString(), "--status"),
                "field 'seeds': seed 7 is listed twice");
    }

    /** A sparse file: its size, but no disk. */
    private Path sparse(String name, long size) throws IOException {
        Path f = dir.resolve(name);
        try (SeekableByteChannel ch = Files.newByteChannel(f, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE,
                StandardOpenOption.SPARSE)) {
            ch.position(size - 1);
            ch.write(ByteBuffer.wrap(new byte[] {'}'}));
        }
        return f;
    }

    @Test
    void hugeFilesAndDevicesAreRefusedBeforeTheyAreRead() throws IOException {
        Path big = sparse("c.json", 3L << 30);
        String out = dir.resolve("o").toString();
        assertOneLine(CliRun.of("run", "EXP02", "--config", big.toString(), "--out", out, "--no-progress"),
                big + ": ", "3.0 GiB, more than the 64.0 MiB an input file may have");
        assertOneLine(CliRun.of("run", "EXP02", "--config", "/dev/zero", "--out", out, "--no-progress"),
                "/dev/zero", "is not a regular file (a device, FIFO or socket)");
        Path scene = sparse("scene.json", 3L << 30);
        assertOneLine(CliRun.of("sense", scene.toString(), "--pose", "0,0,0"), "scene.json",
                "3.0 GiB, more than the 16.0 MiB a scene may have");
        assertOneLine(CliRun.of("sense", "/dev/zero", "--pose", "0,0,0"), "/dev/zero", "is not a regular file");
        Path design = sparse("design.json", 3L << 30);
        assertOneLine(CliRun.of("sweep", design.toString(), "--out", out, "--status"), "design.json",
                "3.0 GiB, more than the 16.0 MiB a sweep design may have");
        assertFalse(Files.exists(dir.resolve("o")));
    }

    @Test
    void aFifoIsRefusedWithoutBlocking() throws Exception {
        Path fifo = dir.resolve("fifo.json");
        Process p = new ProcessBuilder("mkfifo", fifo.toString()).start();
        if (p.waitFor() != 0) {
            return; // no mkfifo here
        }
        assertOneLine(CliRun.of("run", "EXP02", "--config", fifo.toString(), "--out", dir.resolve("o").toString(),
                "--no-progress"), fifo.toString(), "is not a regular file (a device, FIFO or socket)");
        assertOneLine(CliRun.of("sweep", fifo.toString(), "--out", dir.resolve("o").toString(), "--status"),
                "is not a regular file");
    }

    @Test
    void aHugeMetricsFileIsRefusedByTheReport() throws IOException {
        Path out = dir.resolve("r");
        CliRun r = CliRun.of("run", "EXP01", "--episodes", "1", "--test-runs", "1", "--config", small().toString(),
                "--out", out.toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        Path train = out.resolve("EXP01-sonar-nearest/seed-1/train.csv");
        Files.delete(train);
        Files.move(sparse("train.csv", 3L << 30), train);
        assertOneLine(CliRun.of("report", out.toString(), "--report", dir.resolve("rep.md").toString()),
                train.toString(), "3.0 GiB, more than the 256.0 MiB a results file may have");
    }

    @Test
    void anInputInsideTheRunFolderIsNeverWritten() throws IOException {
        Path out = dir.resolve("r3");
        CliRun r = CliRun.of("run", "EXP02", "--seed", "9", "--episodes", "1", "--test-runs", "0", "--config",
                small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        Path input = dir.resolve("mine.json");
        Files.writeString(input, "{\"maxActions\": 20, \"testMaxActions\": 15, \"episodes\": 2}");
        Path inside = out.resolve("EXP02-focus/seed-9/train.csv");
        Files.copy(input, inside, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Files.delete(out.resolve("EXP02-focus/seed-9/summary.json"));
        byte[] before = Files.readAllBytes(inside);
        assertOneLine(CliRun.of("run", "EXP02", "--seed", "9", "--config", inside.toString(), "--out", out.toString(),
                "--no-progress"), "--out " + out, "lies inside it, where this command writes");
        Path link = dir.resolve("link");
        Files.createSymbolicLink(link, out);
        assertOneLine(CliRun.of("run", "EXP02", "--seed", "9", "--config", inside.toString(), "--out", link.toString(),
                "--no-progress"), "--out " + link, "lies inside it, where this command writes");
        assertEquals(-1L, java.util.Arrays.mismatch(before, Files.readAllBytes(inside)), "the input is unchanged");
    }

    @Test
    void plotsAreNeverWrittenThroughASymlinkedFolder() throws IOException {
        Path out = dir.resolve("r");
        CliRun r = CliRun.of("run", "EXP01", "--episodes", "1", "--test-runs", "1", "--config", small().toString(),
                "--out", out.toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        Path tree = Files.createDirectories(dir.resolve("tracked"));
        Files.createSymbolicLink(dir.resolve("rep"), tree);
        assertOneLine(CliRun.of("report", out.toString(), "--report", dir.resolve("rep.md").toString()),
                "(its plots) " + dir.resolve("rep") + ": is a symbolic link (to " + tree + ")");
        try (Stream<Path> s = Files.list(tree)) {
            assertEquals(0, s.count(), "nothing was written into the other tree");
        }
    }

    @Test
    void aHugeCheckpointIsRefusedOnResumeAndAMovedOneByTheDemo() throws IOException {
        Path out = dir.resolve("r");
        CliRun first = CliRun.of("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2", "--test-runs",
                "0", "--config", small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(0, first.exit(), first.err());
        copyTree(out.resolve("EXP02-salience/seed-3/checkpoint"), out.resolve("EXP02-salience/seed-5/checkpoint"));
        assertOneLine(CliRun.of("demo", "EXP02", "--mode", "salience", "--seed", "5", "--results", out.toString(),
                "--frames", "2", "--png", dir.resolve("d.png").toString(), "--no-progress"),
                "the checkpoint belongs to another run (field 'seed': checkpoint 3, this run 5)");
        Path marker = out.resolve("EXP02-salience/seed-3/checkpoint/checkpoint.json");
        Files.delete(out.resolve("EXP02-salience/seed-3/summary.json"));
        Files.delete(marker);
        Files.move(sparse("checkpoint.json", 3L << 30), marker);
        assertOneLine(CliRun.of("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2", "--test-runs",
                "0", "--config", small().toString(), "--out", out.toString(), "--no-progress", "--resume"),
                marker.toString(), "3.0 GiB, more than the 4.0 MiB a checkpoint file may have");
    }
}
