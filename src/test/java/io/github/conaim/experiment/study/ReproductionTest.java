package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.results.ResultsLock;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.run.Checkpoint;
import io.github.conaim.experiment.run.ExperimentRunTest;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReproductionTest {

    @TempDir
    Path out;

    private static final Job JOB = new Job(ExperimentRunTest.EXP01, 4);

    /** Records what a reproduction reports. */
    private static class Recorder implements Reproduction.Listener {
        final List<String> events = Collections.synchronizedList(new ArrayList<>());

        @Override
        public void progress(Job job, String phase, int done, int total, double recentMeanReward) {
            events.add(job + " " + phase + " " + done + "/" + total);
        }

        @Override
        public void finished(Job job, RunResult result) {
            events.add(job + " finished");
        }

        @Override
        public void skipped(Job job) {
            events.add(job + " skipped");
        }
    }

    @Test
    void aJobIsStoredThenSkipped() {
        ExperimentConfig p = ExperimentRunTest.small();
        Recorder rec = new Recorder();
        RunResult r = new Reproduction(p, out, false).runJob(JOB, rec);
        assertNotNull(r);
        assertTrue(ResultsStore.isComplete(JOB.dir(out)));
        // 6 episodes, 2 test runs, then stored
        assertEquals(9, rec.events.size());
        assertEquals("EXP01-sonar/seed-4 train 1/6", rec.events.get(0));
        assertEquals("EXP01-sonar/seed-4 test 2/2", rec.events.get(7));
        assertEquals("EXP01-sonar/seed-4 finished", rec.events.get(8));
        // the final checkpoint stays in the run's folder: it holds the trained table
        assertEquals(6, Checkpoint.read(JOB.dir(out).resolve(Reproduction.CHECKPOINT_DIR)).nextEpisode());
        RunResult stored = ResultsStore.read(JOB.dir(out));
        assertEquals(r.train(), stored.train());

        Recorder again = new Recorder();
        assertNull(new Reproduction(p, out, false).runJob(JOB, again));
        assertEquals(List.of("EXP01-sonar/seed-4 skipped"), again.events);
    }

    @Test
    void aCompleteRunOfOtherParametersIsNotTakenForThisJob() {
        new Reproduction(ExperimentRunTest.small(), out, false).runJob(JOB, new Recorder());
        ExperimentConfig other = ExperimentRunTest.small().toBuilder().episodes(8).rewardCollision(-1).build();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Reproduction(other, out, true).runJob(JOB, new Recorder()));
        assertEquals(JOB.dir(out) + ": holds a complete run made with other parameters (stored vs now: episodes: 6 vs 8;"
                + " rewardCollision: 0.0 vs -1.0); use another output folder, or remove this one to run again",
                e.getMessage());
    }

    @Test
    void anInterruptedJobNeedsResumeAndThenEndsAsAStraightOne() {
        ExperimentConfig p = ExperimentRunTest.small();
        RunResult straight = new Reproduction(p, out.resolve("a"), false).runJob(JOB, new Recorder());

        Path b = out.resolve("b");
        Reproduction.Listener killer = new Recorder() {
            @Override
            public void progress(Job job, String phase, int done, int total, double mean) {
                if (phase.equals("train") && done == 3) {
                    throw new ExperimentRunTest.Interrupted();
                }
            }
        };
        assertThrows(ExperimentRunTest.Interrupted.class, () -> new Reproduction(p, b, false).runJob(JOB, killer));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Reproduction(p, b, false).runJob(JOB, new Recorder()));
        assertEquals(JOB.dir(b) + ": an interrupted run is there; pass --resume to continue it, or remove the folder to"
                + " start again", e.getMessage());

        RunResult resumed = new Reproduction(p, b, true).runJob(JOB, new Recorder());
        assertEquals(2, resumed.resumedFromEpisode());
        assertEquals(straight.train(), resumed.train());
        assertEquals(straight.test(), resumed.test());
        assertEquals(straight.testTrajectories(), resumed.testTrajectories());
        assertEquals(straight.totalCycles(), resumed.totalCycles());
        assertEquals(2, ResultsStore.read(JOB.dir(b)).resumedFromEpisode());
    }

    @Test
    void parallelJobsGiveWhatEachGivesAlone() throws Exception {
        ExperimentConfig p = ExperimentRunTest.small().toBuilder().episodes(3).build();
        List<Job> jobs = Job.sweep(List.of(ExperimentRunTest.EXP01, ExperimentRunTest.EXP02), 2, 1);
        List<RunResult> parallel = new Reproduction(p, out.resolve("par"), false).runAll(jobs, 2, new Recorder());
        assertEquals(4, parallel.size());
        for (int i = 0; i < jobs.size(); i++) {
            RunResult alone = new Reproduction(p, out.resolve("seq"), false).runJob(jobs.get(i), new Recorder());
            assertEquals(alone.train(), parallel.get(i).train(), jobs.get(i).toString());
            assertEquals(alone.test(), parallel.get(i).test(), jobs.get(i).toString());
        }
        for (Job j : jobs) {
            assertTrue(Files.isRegularFile(j.dir(out.resolve("par")).resolve(ResultsStore.SUMMARY)));
        }
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Reproduction(p, out, false).runAll(jobs, 0, new Recorder()));
        assertEquals("--jobs must be positive, got 0", e.getMessage());
    }

    @Test
    void aLiveRunIsToldFromAnInterruptedOne() throws Exception {
        Path dir = JOB.dir(out);
        Files.createDirectories(dir.resolve(Reproduction.CHECKPOINT_DIR));
        Files.writeString(dir.resolve(Reproduction.CHECKPOINT_DIR).resolve(Checkpoint.MARKER), "{}");
        Reproduction r = new Reproduction(ExperimentRunTest.small(), out, false);
        String interrupted = assertThrows(IllegalArgumentException.class, () -> r.checkStored(List.of(JOB)))
                .getMessage();
        assertTrue(interrupted.contains("an interrupted run is there; pass --resume"), interrupted);
        try (ResultsLock live = ResultsLock.acquire(dir)) {
            String m = assertThrows(IllegalArgumentException.class, () -> r.checkStored(List.of(JOB))).getMessage();
            assertTrue(m.startsWith(dir + ": another run (pid " + ProcessHandle.current().pid()), m);
            assertTrue(m.contains("wait for it to finish"), m);
            assertTrue(!m.contains("remove"), "never advises removing a live run: " + m);
        }
    }
}
