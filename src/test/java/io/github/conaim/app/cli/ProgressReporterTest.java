package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.ExperimentId;
import io.github.conaim.experiment.Job;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.learning.StateMode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;

class ProgressReporterTest {

    private static final Job A = new Job(new Configuration(ExperimentId.EXP01, StateMode.SONAR), 1);
    private static final Job B = new Job(new Configuration(ExperimentId.EXP01, StateMode.SONAR), 2);
    private static final Job C = new Job(new Configuration(ExperimentId.EXP01, StateMode.SONAR), 3);

    @Test
    void theBarCountsEpisodesAndTestRunsOfEveryJobWithTheMeanRecentTrainingReward() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ProgressReporter bar = new ProgressReporter("sweep", List.of(A, B, C), 2, 1,
                ProgressReporter.Style.BAR, new PrintStream(bytes, true, StandardCharsets.UTF_8), System::nanoTime)) {
            bar.progress(A, "train", 1, 2, 4.0);
            bar.progress(B, "train", 1, 2, 8.0);
            bar.progress(A, "train", 2, 2, 5.0);
            bar.progress(B, "train", 2, 2, 8.0);
            bar.progress(A, "test", 1, 1, 100.0); // test rewards are not training's recent mean
            bar.progress(B, "test", 1, 1, 100.0);
            bar.skipped(C);                       // a skipped job counts whole: 3 steps
        }
        String text = bytes.toString(StandardCharsets.UTF_8);
        // (2 episodes + 1 test run) × 3 jobs = 9 steps, all done; the mean of A's 5.0 and B's 8.0
        assertTrue(text.contains("9/9"), text);
        assertTrue(text.contains("reward(last window) 6.5"), text);
    }

    @Test
    void withoutATerminalItPrintsOnePlainLineEveryFewSecondsWithTheEta() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        long[] now = {0};
        long tick = ProgressReporter.PLAIN_INTERVAL_NANOS;
        try (ProgressReporter p = new ProgressReporter("reproduce", List.of(A, B), 3, 1, ProgressReporter.Style.PLAIN,
                new PrintStream(bytes, true, StandardCharsets.UTF_8), () -> now[0])) {
            p.progress(A, "train", 1, 3, 2.0);     // too soon for a line
            now[0] = tick;
            p.progress(A, "train", 2, 3, 4.0);     // 2 of 8 in 5 s: 6 more take 15 s
            now[0] = tick + 1;
            p.progress(A, "train", 3, 3, 6.0);     // too soon again
            now[0] = 2 * tick;
            p.skipped(B);                          // 7 of 8; skipped work does not speed up the ETA
        }
        List<String> lines = bytes.toString(StandardCharsets.UTF_8).lines().toList();
        assertEquals(List.of(
                "reproduce: 2/8 episodes (25%), reward(last window) 4.0, ETA 15s",
                "reproduce: 7/8 episodes (88%), reward(last window) 6.0, ETA 3s",
                "reproduce: 7/8 episodes in 10s, reward(last window) 6.0"), lines);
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
