package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.study.Job;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.learning.StateMode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;

class ProgressReporterTest {

    private static final Job A = new Job(new Configuration(Experiment.EXP01, StateMode.SONAR), 1);
    private static final Job B = new Job(new Configuration(Experiment.EXP01, StateMode.SONAR), 2);
    private static final Job C = new Job(new Configuration(Experiment.EXP01, StateMode.SONAR), 3);

    @Test
    void theBarCountsEpisodesAndTestRunsApartWithTheMeanRecentTrainingRewardInEightyColumns() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        long[] now = {0};
        try (ProgressReporter bar = new ProgressReporter("EXP03-salience/seed-3", List.of(A, B, C), 2, 1,
                ProgressReporter.Style.BAR, new PrintStream(bytes, true, StandardCharsets.UTF_8), () -> now[0])) {
            bar.progress(A, "train", 1, 2, 4.0);
            bar.progress(B, "train", 1, 2, 8.0);
            bar.progress(A, "train", 2, 2, 5.0);
            bar.progress(B, "train", 2, 2, 8.0);
            bar.progress(A, "test", 1, 1, 100.0); // test rewards are not training's recent mean
            bar.progress(B, "test", 1, 1, 100.0);
            now[0] = ProgressReporter.BAR_INTERVAL_NANOS;
            bar.skipped(C);                       // a skipped job counts whole: 2 episodes and 1 test run
            String line = bar.barLine(now[0]);
            assertTrue(line.length() <= 79, line.length() + ": " + line);
            assertTrue(line.contains("ep 6/6 test 3/3 R 6.5 ETA -"), line);
        }
        String text = bytes.toString(StandardCharsets.UTF_8);
        // the last line: (2 episodes + 1 test run) × 3 jobs, all done; the mean of A's 5.0 and B's 8.0
        assertTrue(text.endsWith("EXP03-salience/seed-3: 6/6 training episodes, 3/3 test runs in 0s, reward(last"
                + " window) 6.5\n"), text);
        String[] redrawn = text.substring(0, text.lastIndexOf('\r')).split("\r");
        assertTrue(redrawn.length >= 2 && redrawn[1].startsWith("EXP03-salience/seed-3 100% [###"), "drawn: " + text);
        for (String l : redrawn) {
            assertTrue(l.length() <= 79, l.length() + ": " + l);
        }
    }

    @Test
    void aLongTaskNameIsCutSoThatTheLineStillFits() {
        ProgressReporter bar = new ProgressReporter("reproduce calibrated and a very long name for the task", List.of(A),
                1000, 9, ProgressReporter.Style.BAR, new PrintStream(new ByteArrayOutputStream(), true,
                StandardCharsets.UTF_8), () -> 0L);
        String line = bar.barLine(0);
        assertTrue(line.length() <= 79, line);
        assertTrue(line.contains("[.........."), line);
        assertTrue(line.endsWith("ep 0/1000 test 0/9 R 0.0 ETA -"), line);
    }

    @Test
    void withoutATerminalItPrintsOnePlainLineEveryFewSecondsAndTheEtaOnlyAfterTheWarmUp() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        long[] now = {0};
        long tick = ProgressReporter.PLAIN_INTERVAL_NANOS;
        try (ProgressReporter p = new ProgressReporter("reproduce", List.of(A, B), 30, 2, ProgressReporter.Style.PLAIN,
                new PrintStream(bytes, true, StandardCharsets.UTF_8), () -> now[0])) {
            p.progress(A, "train", 1, 30, 2.0);    // too soon for a line
            now[0] = tick;
            p.progress(A, "train", 2, 30, 4.0);    // 5 s: still warming up, no ETA
            now[0] = 2 * tick;
            p.progress(A, "train", 3, 30, 6.0);    // 10 s: the warm-up ends here, with 3 done
            now[0] = 3 * tick - 1;
            for (int k = 4; k <= 12; k++) {
                p.progress(A, "train", k, 30, 6.0); // no line: too soon
            }
            now[0] = 3 * tick;
            p.progress(A, "train", 13, 30, 6.0);   // 10 in the 5 s after the warm-up: 2 per second, 51 to go
            p.skipped(B);                          // 30 + 2 more; skipped work does not speed up the ETA
        }
        List<String> lines = bytes.toString(StandardCharsets.UTF_8).lines().toList();
        assertEquals(List.of(
                "reproduce: 2/60 training episodes, 0/4 test runs (3%), reward(last window) 4.0, ETA after warm-up",
                "reproduce: 3/60 training episodes, 0/4 test runs (5%), reward(last window) 6.0, ETA after warm-up",
                "reproduce: 13/60 training episodes, 0/4 test runs (20%), reward(last window) 6.0, ETA 26s",
                "reproduce: 43/60 training episodes, 2/4 test runs in 15s, reward(last window) 6.0"), lines);
        assertTrue(lines.stream().noneMatch(l -> l.contains("\r") || l.contains("\u001b")), "no terminal control");
    }

    @Test
    void durationsReadAsAPersonWouldWriteThem() {
        assertEquals("42s", ProgressReporter.duration(41.6));
        assertEquals("3m 05s", ProgressReporter.duration(185));
        assertEquals("1h 02m", ProgressReporter.duration(3725));
    }

    @Test
    void aDisabledBarWritesNothing() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ProgressReporter bar = new ProgressReporter("x", List.of(A), 2, 1, false,
                new PrintStream(bytes, true, StandardCharsets.UTF_8))) {
            bar.progress(A, "train", 1, 2, 4.0);
        }
        assertEquals(0, bytes.size());
    }
}
