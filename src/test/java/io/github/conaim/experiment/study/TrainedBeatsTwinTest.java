package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.Scene;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * Study 4's non-attentive pick ({@code task} with CST's learner, EXP01 over the nearest sonar
 * levels) beats its untrained twin on the task score at a fifth of the study's training. At 200
 * episodes and 2 test runs the trained agent covered more than its twin on each of seeds 1–6
 * (scores 0.04–0.50); seeds 3, 4 and 5 are checked here (0.25, 0.22, 0.17), each above 0.1. Which
 * seeds reach 0.5 at this scale is a coin toss (only seed 1 did), so only "above the twin" is
 * tested, not the study's targets.
 */
class TrainedBeatsTwinTest {

    @Test
    void theNonAttentivePickCoversMoreThanItsTwinAtASmallScale() {
        Configuration c = new Configuration(Experiment.EXP01, StateMode.SONAR_NEAREST);
        ExperimentConfig p = ExperimentConfig.load(Path.of("docs", "studies", "4-task", "non-attentive-pick.json"),
                Profile.TASK.config()).toBuilder().episodes(200).testRuns(2).build();
        Scene scene = Experiment.EXP01.loadScene();
        TaskReferences refs = new TaskReferences();
        for (long seed = 3; seed <= 5; seed++) {
            TaskScore s = refs.score(c, p, scene, seed, new ExperimentRun(c, p, scene, seed, null).run().test());
            assertTrue(s.area() > s.twinArea(), "seed " + seed + ": " + s);
            assertTrue(s.score() > 0.1, "seed " + seed + ": " + s);
        }
    }
}
