package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryObject;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ProgressRewardTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");

    /** From (1, 2) heading 30°, to (1.3, 2.4): 0.3·cos 30° + 0.4·sin 30° = 0.259808 + 0.2 = 0.459808 m. */
    @Test
    void forwardDistanceIsTheDisplacementAlongTheStartHeading() {
        Pose from = new Pose(1.0, 2.0, Math.PI / 6);
        assertEquals(0.4598076211, ProgressReward.forwardDistance(from, new Pose(1.3, 2.4, 0.0)), 1e-9);
        // straight back along a heading of 90°: −0.5 m; sideways: 0
        Pose north = new Pose(0, 0, Math.PI / 2);
        assertEquals(-0.5, ProgressReward.forwardDistance(north, new Pose(0, -0.5, Math.PI / 2)), 1e-12);
        assertEquals(0.0, ProgressReward.forwardDistance(north, new Pose(0.7, 0, 0)), 1e-12);
    }

    /** Base 1 (forward), 2 per metre, moved 0.1 m along yaw 0: 1 + 0.2 = 1.2; a collision earns the base alone. */
    @Test
    void addsThePerMetreTermOfTheLastTrackedStep() {
        MemoryObject pose = new MemoryObject();
        ProgressReward r = new ProgressReward(ActionRewards.thesis(), 2.0, pose);
        RewardFunction.Step forward = new RewardFunction.Step(Action.MOVE_FORWARD, 0, 1, false);
        assertEquals(1.0, r.reward(forward), 0.0, "no pose tracked yet: no term");
        pose.setI(new Pose(0, 0, 0));
        r.track();
        assertEquals(1.0, r.reward(forward), 0.0, "one pose tracked: no step yet");
        pose.setI(new Pose(0.1, 0.05, 0.3));
        r.track();
        assertEquals(1.2, r.reward(forward), 1e-12);
        assertEquals(0.0, r.reward(new RewardFunction.Step(Action.MOVE_FORWARD, 0, RewardFunction.Step.NONE, true)),
                0.0, "the collision's reward alone");
        assertThrows(IllegalArgumentException.class, () -> new ProgressReward(ActionRewards.thesis(), Double.NaN, pose));
    }

    /**
     * End to end: in a learning agent each credited reward is the action's eq. 7.3 reward plus 3
     * per metre moved forward between the poses before and after the action.
     */
    @Test
    void aLearnersCreditedRewardIsTheActionsPlusItsProgress() {
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE)
                .withRewards(AgentSpec.Rewards.THESIS.withProgress(3.0));
        SimOutsideCommunication body = SimOutsideCommunication.of(STATIC);
        LearningAgent agent = LearningAgent.build(spec, body, 5L);
        agent.learner().setEpsilonSchedule(null);
        agent.q().setEpsilon(0.5);
        List<Pose> poses = new ArrayList<>();
        poses.add(body.resetRandom(3L));
        List<Action> actions = new ArrayList<>();
        List<Double> credited = new ArrayList<>();
        LearnerCodelet l = agent.learner();
        Episode.Outcome o = Episode.run(agent, body, 0, 60, new Episode.Observer() {
            @Override
            public void afterMind(EpisodicAgent a, int t) {
                actions.add(l.getLastAction());
                credited.add(l.getLastReward());
            }

            @Override
            public void afterBody(SimulatedBody b, int t) {
                poses.add(body.getGroundTruth().getData());
            }
        });
        int checked = 0;
        boolean moved = false;
        for (int t = 1; t < actions.size(); t++) {
            Action a = actions.get(t - 1);
            double base = ActionRewards.thesis().reward(new RewardFunction.Step(a, 0, 0, false));
            double d = ProgressReward.forwardDistance(poses.get(t - 1), poses.get(t));
            moved |= d > 0.01;
            assertEquals(base + 3.0 * d, credited.get(t), 1e-12, "reward of action " + (t - 1));
            checked++;
        }
        assertTrue(checked > 10 && moved, checked + " steps checked, moved " + moved + ", outcome " + o);
    }

    /** The environment's reward reads the same step: the action's reward plus the progress term. */
    @Test
    void anEnvironmentsRewardIsTheActionsPlusItsProgress() {
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE)
                .withRewards(AgentSpec.Rewards.THESIS.withProgress(3.0));
        Environment env = LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(20);
        Pose before = env.reset(3L).info().pose();
        for (int t = 0; t < 5; t++) {
            Environment.StepResult s = env.step(Action.MOVE_FORWARD);
            double d = ProgressReward.forwardDistance(before, s.info().pose());
            assertTrue(d > 0.01, "moved " + d);
            assertEquals(1.0 + 3.0 * d, s.reward(), 1e-12);
            before = s.info().pose();
        }
    }
}
