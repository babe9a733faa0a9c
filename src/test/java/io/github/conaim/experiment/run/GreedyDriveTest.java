package io.github.conaim.experiment.run;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.robot.Pose;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class GreedyDriveTest {

    @TempDir
    Path dir;

    @Test
    void fromAFinalCheckpointItDrivesTheRunsTestRuns() {
        ExperimentConfig p = ExperimentRunTest.small();
        Configuration c = ExperimentRunTest.EXP02;
        ExperimentRun.Output o = new ExperimentRun(c, p, ExperimentRunTest.STATIC, 9, dir).run();
        GreedyDrive d = GreedyDrive.fromCheckpoint(c, p, ExperimentRunTest.STATIC, 9, dir);
        assertEquals(-1, d.episode());
        assertNull(d.salience());
        int[] total = new int[3];
        for (int k = 0; k < 2; k++) {
            EpisodeMetrics run = o.test().get(k);
            List<Pose> expected = new ArrayList<>();
            for (TimedPose tp : o.testTrajectories().get(k)) {
                expected.add(tp.pose());
            }
            List<AttentionSample> trace = o.attentionTrace();
            int t = 0;
            do {
                d.cycle();
                assertEquals(k, d.episode());
                if (k == 0 && !d.episodeEnded()) {
                    // the same salience and winner, cycle by cycle
                    assertArrayEquals(trace.get(t).salience(), d.salience(), "cycle " + t);
                    assertEquals(trace.get(t).winner(), d.winner(), "cycle " + t);
                }
                t++;
            } while (!d.episodeEnded());
            assertEquals(expected, d.trajectory(), "test run " + k);
            assertEquals(run.steps(), d.steps());
            assertEquals(run.totalReward(), d.episodeReward());
            assertEquals(run.collided(), d.lastEpisodeCollided());
            for (int a = 0; a < 3; a++) {
                total[a] += run.actionCount(a);
            }
        }
        assertArrayEquals(total, d.actionCounts());
        assertEquals(2, d.episodesEnded());
        d.cycle();
        assertEquals(2, d.episode(), "a third episode begins from test stream index 2");
        assertFalse(d.episodeEnded() && d.steps() == 0);
    }

    @Test
    void skippingAnEpisodeStartsTheNext() {
        ExperimentConfig p = ExperimentRunTest.small();
        new ExperimentRun(ExperimentRunTest.EXP01, p, ExperimentRunTest.STATIC, 2, dir).run();
        GreedyDrive d = GreedyDrive.fromCheckpoint(ExperimentRunTest.EXP01, p, ExperimentRunTest.STATIC, 2, dir);
        d.cycle();
        d.skipEpisode();
        assertTrue(d.episodeEnded());
        d.cycle();
        assertEquals(1, d.episode());
        assertEquals(1, d.steps());
        assertEquals(2, d.trajectory().size());
        assertNull(d.salience(), "a non-attentive agent has no salience map");
        assertEquals(-1, d.winner());
    }

    @Test
    void withoutACheckpointThereIsNothingToDrive() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GreedyDrive.fromCheckpoint(
                ExperimentRunTest.EXP01, ExperimentRunTest.small(), ExperimentRunTest.STATIC, 1, dir));
        assertEquals(dir + ": no checkpoint (checkpoint.json) there", e.getMessage());
    }
}
