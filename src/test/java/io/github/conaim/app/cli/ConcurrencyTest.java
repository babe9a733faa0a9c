package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.results.ResultsStore;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Commands racing into one folder: each either finishes or is refused with one line naming the
 * holder, never fails half-way on another's files, and what is left is complete and readable.
 * Every wait is bounded.
 */
class ConcurrencyTest {

    private static final long BOUND_S = 300;

    @TempDir
    Path dir;

    /** Runs the commands at once, each in its own thread; @return their results, in order */
    private static List<CliRun> together(List<String[]> commands) throws Exception {
        ExecutorService pool = Executors.newFixedThreadPool(commands.size());
        CountDownLatch go = new CountDownLatch(1);
        try {
            List<Future<CliRun>> futures = new ArrayList<>();
            for (String[] c : commands) {
                Callable<CliRun> task = () -> {
                    go.await();
                    return CliRun.of(c);
                };
                futures.add(pool.submit(task));
            }
            go.countDown();
            List<CliRun> out = new ArrayList<>();
            for (Future<CliRun> f : futures) {
                out.add(f.get(BOUND_S, TimeUnit.SECONDS));
            }
            return out;
        } finally {
            pool.shutdownNow();
        }
    }

    /** Exit 0, or exit 2 with one line saying another run holds the folder and what to do. */
    private static void finishedOrToldBusy(CliRun r) {
        if (r.exit() == 0) {
            return;
        }
        assertEquals(2, r.exit(), r.err());
        String e = r.err().strip();
        assertFalse(e.contains("\n"), e);
        assertTrue(e.contains("is writing into this folder; wait for it to finish"), e);
        assertFalse(e.contains("remove the folder"), "never advises removing a live run: " + e);
    }

    /**
     * Runs the command once the refused runs' other workers are done. The runs here share this JVM:
     * a refused run returns while a worker it had started still finishes its job and holds that
     * job's lock (a separate process would end with its workers), so the command is retried while it
     * is told busy, for at most 120 s.
     */
    private static CliRun afterTheirWorkers(String... args) throws InterruptedException {
        long end = System.nanoTime() + 120_000_000_000L;
        CliRun r = CliRun.of(args);
        while (r.exit() == 2 && r.err().contains("is writing into this folder") && System.nanoTime() < end) {
            Thread.sleep(200);
            r = CliRun.of(args);
        }
        return r;
    }

    private static void allReadable(Path root) throws IOException {
        try (Stream<Path> s = Files.walk(root)) {
            for (Path summary : s.filter(p -> p.getFileName().toString().equals(ResultsStore.SUMMARY)).toList()) {
                ResultsStore.read(summary.getParent());
            }
        }
    }

    @Test
    void twoSweepsIntoOneFolder() throws Exception {
        Path d = dir.resolve("d.json");
        Files.writeString(d, ProvenanceTest.DESIGN.formatted("race", 2, "0", "-10"));
        String out = dir.resolve("o").toString();
        List<CliRun> rs = together(List.of(new String[] {"sweep", d.toString(), "--out", out, "--jobs", "1"},
                new String[] {"sweep", d.toString(), "--out", out, "--jobs", "1"}));
        rs.forEach(ConcurrencyTest::finishedOrToldBusy);
        CliRun last = afterTheirWorkers("sweep", d.toString(), "--out", out, "--jobs", "1");
        assertEquals(0, last.exit(), last.err());
        CliRun status = CliRun.of("sweep", d.toString(), "--out", out, "--status");
        assertTrue(status.out().contains("2 of 2 training jobs complete"), status.out());
        allReadable(Path.of(out));
    }

    @Test
    void aSweepWithADuplicatedJob() throws Exception {
        Path d = dir.resolve("d.json");
        Files.writeString(d, ProvenanceTest.DESIGN.formatted("dup", 2, "0", "-10"));
        CliRun r = CliRun.of("sweep", d.toString(), "--out", dir.resolve("o").toString(), "--job", "1,0,1", "--jobs",
                "3");
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains(": 2 jobs in"), r.out());
        allReadable(dir.resolve("o"));
    }

    @Test
    void twoReproducesIntoOneFolder() throws Exception {
        Path cfg = dir.resolve("small.json");
        Files.writeString(cfg, "{\"maxActions\": 20, \"testMaxActions\": 15}");
        String out = dir.resolve("o").toString();
        String[] reproduce = {"reproduce", "--profile", "thesis", "--only", "EXP01", "--seeds", "2", "--episodes", "2", "--test-runs", "1",
            "--config", cfg.toString(), "--out", out, "--no-report", "--jobs", "2", "--no-progress"};
        List<CliRun> rs = together(List.of(reproduce, reproduce.clone()));
        rs.forEach(ConcurrencyTest::finishedOrToldBusy);
        CliRun last = afterTheirWorkers(reproduce);
        assertEquals(0, last.exit(), last.err());
        allReadable(Path.of(out));
        assertTrue(ResultsStore.isComplete(Path.of(out, "thesis", "EXP01-sonar", "seed-1")));
        assertTrue(ResultsStore.isComplete(Path.of(out, "thesis", "EXP01-sonar", "seed-2")));
    }
}
