package io.github.conaim.experiment.results;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import java.util.List;
import org.junit.jupiter.api.Test;

class RunResultTest {

    private static final Configuration EXP02 = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
    private static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);

    private static EpisodeMetrics row(String phase, int episode, int... counts) {
        int steps = 0;
        for (int c : counts) {
            steps += c;
        }
        return new EpisodeMetrics(phase, episode, steps, steps, false, 0, 1, 1, counts);
    }

    private static List<TimedPose> path() {
        return List.of(TimedPose.of(0, 0, 0, 0), TimedPose.of(100, 0.1, 0, 0));
    }

    private static RunResult run(Configuration c, List<String> names, List<EpisodeMetrics> train,
            List<EpisodeMetrics> test, List<List<TimedPose>> paths, List<AttentionSample> attention) {
        return new RunResult(c, 1, ExperimentConfig.defaults(), names, train, test, paths, attention, 2.0, 40);
    }

    @Test
    void aResumedRunsSpeedIsOverTheCyclesItRan() {
        List<String> names = RunResult.actionNames(ActionSet.GO_TO_SALIENCE);
        // 40 cycles in all, 10 of them after the resume, in 2 s: 5 cycles/s, not 20
        RunResult r = new RunResult(EXP02, 1, ExperimentConfig.defaults(), names, List.of(row("train", 0, 1, 2, 3)),
                List.of(), List.of(), List.of(), 2.0, 40, 1, 10);
        assertEquals(5.0, r.cyclesPerSecond());
        String json = ResultsStore.summaryJson(r);
        assertTrue(json.contains("\"cyclesRun\" : 10"), json);
        RunResult straight = run(EXP02, names, List.of(row("train", 0, 1, 2, 3)), List.of(), List.of(), List.of());
        assertTrue(!ResultsStore.summaryJson(straight).contains("cyclesRun"), "a straight run's summary is unchanged");
    }

    @Test
    void meansAreOverTheTestRuns() {
        RunResult r = run(EXP02, RunResult.actionNames(ActionSet.GO_TO_SALIENCE),
                List.of(row("train", 0, 1, 2, 3)), List.of(row("test", 0, 4, 6, 0), row("test", 1, 2, 10, 2)),
                List.of(path(), path()), List.of());
        assertEquals(8.0, r.meanTestActionCount(io.github.conaim.learning.Action.ROTATE_TOWARDS_WINNER));
        assertEquals(12.0, r.testStats().meanSteps());
        assertEquals(20.0, r.cyclesPerSecond());
        assertEquals("EXP02-salience", r.slug());
    }

    @Test
    void partsThatDisagreeAreRejected() {
        List<String> names = RunResult.actionNames(ActionSet.GO_TO_SALIENCE);
        List<EpisodeMetrics> test = List.of(row("test", 0, 1, 1, 1));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> run(EXP02,
                RunResult.actionNames(ActionSet.NON_ATTENTIVE), List.of(), List.of(), List.of(), List.of()));
        assertTrue(e.getMessage().contains("action names must be [MOVE_FORWARD, ROTATE_TOWARDS_WINNER, DO_NOTHING]"),
                e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> run(EXP02, names, List.of(), test, List.of(),
                List.of()));
        assertEquals("one trajectory per test run: 1 test runs, 0 trajectories", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> run(EXP02, names, test, List.of(), List.of(),
                List.of()));
        assertTrue(e.getMessage().contains("the train rows must have phase 'train'"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> run(EXP02, names, List.of(row("train", 0, 1, 2)),
                List.of(), List.of(), List.of()));
        assertTrue(e.getMessage().contains("2 action counts, the action set has 3"), e.getMessage());
        List<AttentionSample> trace = List.of(new AttentionSample(0, new double[8], -1));
        e = assertThrows(IllegalArgumentException.class, () -> run(EXP01,
                RunResult.actionNames(ActionSet.NON_ATTENTIVE), List.of(), List.of(), List.of(), trace));
        assertTrue(e.getMessage().contains("non-attentive"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new AttentionSample(0, new double[7], 0));
        assertThrows(IllegalArgumentException.class, () -> new AttentionSample(0, new double[8], 8));
    }

    @Test
    void theRunnersOutputCarriesOverPartForPart() {
        List<String> names = RunResult.actionNames(ActionSet.GO_TO_SALIENCE);
        io.github.conaim.robot.Pose p0 = new io.github.conaim.robot.Pose(1, 2, 0.5);
        io.github.conaim.robot.Pose p1 = new io.github.conaim.robot.Pose(1.1, 2, 0.5);
        double[] salience = {0, 0.1, 0.2, 0.9, 0.3, 0, 0, 0};
        ExperimentRun.Output out = new ExperimentRun.Output(EXP02, 7, ExperimentConfig.defaults(), names,
                List.of(row("train", 0, 1, 2, 3), row("train", 1, 3, 2, 1)), List.of(row("test", 0, 4, 6, 0)),
                List.of(List.of(new TimedPose(0, p0), new TimedPose(100, p1))),
                List.of(new AttentionSample(0, salience, 3),
                        new AttentionSample(100, new double[8], -1)), 123, 1);
        RunResult r = RunResult.of(out, 4.5);
        assertEquals(7, r.seed());
        assertEquals(List.of(List.of(new TimedPose(0, p0), new TimedPose(100, p1))), r.testTrajectories());
        assertEquals(List.of(new AttentionSample(0, salience, 3), new AttentionSample(100, new double[8], -1)),
                r.attention());
        assertEquals(123, r.totalCycles());
        assertEquals(4.5, r.wallSeconds());
        assertEquals(1, r.resumedFromEpisode());
        assertEquals(out.train(), r.train());
        assertThrows(IllegalArgumentException.class, () -> new RunResult(EXP02, 7, ExperimentConfig.defaults(),
                names, out.train(), out.test(), r.testTrajectories(), List.of(), 1, 1, 3),
                "cannot resume after the last episode");
    }

    @Test
    void aRunOfNoWallTimeHasNoSpeed() {
        ExperimentConfig config = ExperimentConfig.defaults();
        RunResult r = new RunResult(EXP01, 0, config, RunResult.actionNames(ActionSet.NON_ATTENTIVE), List.of(),
                List.of(), List.of(), List.of(), 0, 0);
        assertEquals(config, r.config());
        assertTrue(Double.isNaN(r.cyclesPerSecond()));
    }
}
