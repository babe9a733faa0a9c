package io.github.conaim.experiment.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

public class ExperimentRunTest {

    public static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
    public static final Configuration EXP02 = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
    static final Scene STATIC = new SceneLoader().loadStandard("static");

    @TempDir
    Path dir;

    /** A small run: 6 episodes of at most 40 actions, checkpoints every 2, 2 test runs of 30. */
    public static ExperimentConfig small() {
        return ExperimentConfig.builder().episodes(6).maxActions(40).checkpointEvery(2).testRuns(2).testMaxActions(30)
                .windowSize(3).build();
    }

    /** Stops a run from its progress listener, as a kill would. */
    public static final class Interrupted extends RuntimeException {
        private static final long serialVersionUID = 1L;
    }

    static RunProgress stopAt(String phase, int done) {
        return (ph, d, total, mean) -> {
            if (ph.equals(phase) && d == done) {
                throw new Interrupted();
            }
        };
    }

    static void assertSameOutput(ExperimentRun.Output a, ExperimentRun.Output b) {
        assertEquals(a.actionNames(), b.actionNames());
        assertEquals(a.train(), b.train());
        assertEquals(a.test(), b.test());
        assertEquals(a.testTrajectories(), b.testTrajectories());
        assertEquals(a.attentionTrace(), b.attentionTrace());
        assertEquals(a.totalCycles(), b.totalCycles());
        assertEquals(a.params().toJson(), b.params().toJson());
    }

    @Test
    void aRunHasTheShapeOfItsParameters() {
        ExperimentRun.Output o = new ExperimentRun(EXP02, small(), STATIC, 1, null).run();
        assertEquals(6, o.train().size());
        assertEquals(2, o.test().size());
        assertEquals(List.of("MOVE_FORWARD", "ROTATE_TOWARDS_WINNER", "DO_NOTHING"), o.actionNames());
        long cycles = 0;
        for (EpisodeMetrics m : o.train()) {
            assertTrue(m.steps() >= 1 && m.steps() <= 40, m.toString());
            assertEquals(m.steps(), m.actionCounts()[0] + m.actionCounts()[1] + m.actionCounts()[2]);
            // a truncated episode runs one more cycle, which bootstraps and chooses nothing
            cycles += m.steps() + (m.collided() ? 0 : 1);
            assertFalse(!m.collided() && m.steps() < 40, "an episode ends by a collision or at the action limit");
        }
        for (int k = 0; k < 2; k++) {
            EpisodeMetrics m = o.test().get(k);
            cycles += m.steps() + (m.collided() ? 0 : 1);
            // the start pose, then one pose per action, 100 ms apart
            List<TimedPose> path = o.testTrajectories().get(k);
            assertEquals(m.steps() + 1, path.size());
            assertEquals(100L * m.steps(), path.get(path.size() - 1).tMs());
        }
        assertEquals(cycles, o.totalCycles());
        // the attention trace of test run 0: one sample per cycle, winners are sonar indices or -1
        assertTrue(o.attentionTrace().size() >= o.test().get(0).steps());
        for (AttentionSample s : o.attentionTrace()) {
            assertTrue(s.winner() >= -1 && s.winner() < 8);
        }
        // the learner follows the linear ε decay: by the last episode it is greedy, so training chose
        // every action at some point
        int[] total = new int[3];
        for (EpisodeMetrics m : o.train()) {
            for (int a = 0; a < 3; a++) {
                total[a] += m.actionCount(a);
            }
        }
        for (int a = 0; a < 3; a++) {
            assertTrue(total[a] > 0, "action " + a + " never chosen in training");
        }
    }

    @Test
    void theSameSeedGivesTheSameRunAndAnotherSeedAnotherRun() {
        ExperimentConfig p = small();
        ExperimentRun.Output a = new ExperimentRun(EXP02, p, STATIC, 7, null).run();
        ExperimentRun.Output b = new ExperimentRun(EXP02, p, STATIC, 7, null).run();
        assertSameOutput(a, b);
        ExperimentRun.Output c = new ExperimentRun(EXP02, p, STATIC, 8, null).run();
        assertNotEquals(a.train(), c.train());
        assertNotEquals(a.testTrajectories().get(0).get(0), c.testTrajectories().get(0).get(0),
                "another seed draws other start poses");
    }

    @Test
    void aResumedRunEndsExactlyAsAStraightOne() throws IOException {
        ExperimentConfig p = small();
        Path straight = dir.resolve("straight");
        Path resumed = dir.resolve("resumed");
        ExperimentRun.Output s = new ExperimentRun(EXP02, p, STATIC, 3, straight).run();

        // killed during episode 5's bookkeeping: the checkpoint of episode 4 is the last one, so
        // episode 4 is trained again after the resume
        assertThrows(Interrupted.class,
                () -> new ExperimentRun(EXP02, p, STATIC, 3, resumed).withProgress(stopAt("train", 5)).run());
        assertEquals(4, Checkpoint.read(resumed).nextEpisode());
        assertTrue(Files.exists(resumed.resolve("qtable-000004.bin")));
        assertFalse(Files.exists(resumed.resolve("qtable-000002.bin")), "older checkpoints are removed");

        ExperimentRun.Output r = new ExperimentRun(EXP02, p, STATIC, 3, resumed).run();
        assertEquals(0, s.resumedFromEpisode());
        assertEquals(4, r.resumedFromEpisode());
        assertSameOutput(s, r);
        // the final checkpoints (Q table, learner state, clock, metrics) agree byte for byte
        for (String f : List.of("qtable-000006.bin", "train-000006.csv", Checkpoint.MARKER)) {
            assertEquals(-1L, Files.mismatch(straight.resolve(f), resumed.resolve(f)), f);
        }
    }

    @Test
    void aRunKilledWhileTestingResumesFromTheFinalCheckpoint() {
        ExperimentConfig p = small();
        ExperimentRun.Output s = new ExperimentRun(EXP01, p, STATIC, 5, null).run();
        Path cp = dir.resolve("cp");
        assertThrows(Interrupted.class,
                () -> new ExperimentRun(EXP01, p, STATIC, 5, cp).withProgress(stopAt("test", 1)).run());
        assertEquals(6, Checkpoint.read(cp).nextEpisode());
        ExperimentRun.Output r = new ExperimentRun(EXP01, p, STATIC, 5, cp).run();
        assertEquals(6, r.resumedFromEpisode());
        assertSameOutput(s, r);
    }

    @Test
    void aCheckpointOfOtherParametersIsNotResumed() {
        ExperimentConfig p = small();
        Path cp = dir.resolve("cp");
        assertThrows(Interrupted.class,
                () -> new ExperimentRun(EXP01, p, STATIC, 5, cp).withProgress(stopAt("train", 3)).run());
        ExperimentConfig q = small().toBuilder().alpha(0.25).build();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new ExperimentRun(EXP01, q, STATIC, 5, cp).run());
        assertEquals(cp.resolve(Checkpoint.MARKER) + ": the checkpoint was made with other parameters (checkpoint vs"
                + " now: alpha: 0.5 vs 0.25); resume with the same ones or use a fresh output folder", e.getMessage());
    }

    @Test
    void theWorldStepsTheCyclePeriodOfTheParameters() {
        assertSame(STATIC, small().protocol().runScene(STATIC), "100 ms: the scene as it is");
        ExperimentConfig p = small().toBuilder().cyclePeriodMs(50).testMaxActions(60).build();
        Scene s = p.protocol().runScene(STATIC);
        assertEquals(50, s.world().cyclePeriodMs());
        assertEquals(STATIC.world().subSteps(), s.world().subSteps());

        // forward is the fastest action, (4, 4) rad/s on 0.0975 m wheels: 0.39 m/s, so 0.0195 m per
        // 50 ms cycle; the world must not move the robot 100 ms per cycle
        ExperimentRun.Output o = new ExperimentRun(EXP01, p, STATIC, 2, null).run();
        double longest = 0;
        for (List<TimedPose> path : o.testTrajectories()) {
            for (int i = 1; i < path.size(); i++) {
                assertEquals(50L * i, path.get(i).tMs());
                longest = Math.max(longest, Math.hypot(path.get(i).pose().x() - path.get(i - 1).pose().x(),
                        path.get(i).pose().y() - path.get(i - 1).pose().y()));
            }
        }
        assertTrue(longest <= 0.39 * 0.05 * 1.01, "a step of " + longest + " m");
        assertTrue(longest >= 0.39 * 0.05 * 0.9, "some test action moved forward: " + longest + " m");
    }
}
