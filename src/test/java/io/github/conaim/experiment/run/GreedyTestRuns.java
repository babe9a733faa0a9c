package io.github.conaim.experiment.run;

import io.github.conaim.agent.LearningAgent;
import io.github.conaim.core.SimulatedClock;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.learning.EpsilonSchedule;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The test phase of SPEC §6 (ε = 0, Q frozen, ties broken at random, start poses of the run's
 * "test" stream), run on a table of one's choosing: the final checkpoint of a trained run, or a
 * fresh table (the untrained agent: every Q value 0, so every choice is a tie broken uniformly at
 * random). {@link io.github.conaim.experiment.study.ReducedScaleReproductionTest} checks that on the checkpoint's table it gives
 * exactly the runner's test rows, so the untrained agent is measured the same way.
 */
public final class GreedyTestRuns {

    private GreedyTestRuns() {
    }

    /**
     * @param checkpointDir a run's checkpoint folder (its table, generator and clock are loaded), or
     *                      null for an untrained agent
     */
    public static List<EpisodeMetrics> run(Configuration c, ExperimentConfig p, Scene scene, long seed, Path checkpointDir) {
        SimOutsideCommunication body = SimOutsideCommunication.of(p.protocol().runScene(scene));
        LearningAgent agent = LearningAgent.build(p.agentSpec(c), body, Seeds.derive(seed, "learner", 0));
        if (checkpointDir != null) {
            Checkpoint cp = Checkpoint.read(checkpointDir);
            try {
                agent.q().recoverQ(checkpointDir.resolve(cp.qFile()));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            agent.q().setRandomState(cp.learnerState());
            ((SimulatedClock) agent.mind().getClock()).reset(cp.clockMs());
        }
        LearnerCodelet learner = agent.learner();
        learner.setLearning(false);
        learner.setEpsilonSchedule(EpsilonSchedule.constant(0.0));
        List<EpisodeMetrics> rows = new ArrayList<>();
        for (int k = 0; k < p.testRuns(); k++) {
            Pose start = body.resetRandom(Seeds.derive(seed, "test", k));
            agent.resetPerception();
            learner.beginEpisode(k);
            EpisodeTracker tracker = new EpisodeTracker(false);
            tracker.pose(start);
            boolean collided = false;
            for (int t = 0; ; t++) {
                agent.mind().step();
                tracker.state(learner.getLastState());
                body.step();
                tracker.pose(body.getGroundTruth().getData());
                if (body.isCollided()) {
                    learner.endEpisodeTerminal();
                    collided = true;
                    break;
                }
                if (t + 1 == p.protocol().testMaxActions()) {
                    learner.endEpisodeTruncated();
                    agent.mind().step();
                    break;
                }
            }
            rows.add(new EpisodeMetrics(EpisodeMetrics.TEST, k, learner.getEpisodeReward(), learner.getEpisodeSteps(),
                    collided, tracker.distance(), tracker.areaCells(), tracker.visitedStates(),
                    learner.getActionCounts()));
        }
        return rows;
    }
}
