package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.learning.Action;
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

class EnvironmentTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");
    private static final AgentSpec EXP02 = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);

    /**
     * The environment's cycle is the learning agent's cycle with the decision moved out: fed the
     * actions a learning agent chose, it sees the same states and the body takes the same poses.
     */
    @Test
    void drivenByALearnersActionsItReproducesTheLearnersEpisode() {
        SimOutsideCommunication agentBody = SimOutsideCommunication.of(STATIC);
        LearningAgent agent = LearningAgent.build(EXP02, agentBody, 7L);
        agent.learner().setEpsilonSchedule(null);
        agent.q().setEpsilon(0.3);
        List<Action> actions = new ArrayList<>();
        List<Integer> states = new ArrayList<>();
        List<Pose> poses = new ArrayList<>();
        agentBody.resetRandom(11L);
        LearnerCodelet l = agent.learner();
        Episode.Outcome o = Episode.run(agent, agentBody, 0, 120, new Episode.Observer() {
            @Override
            public void afterMind(EpisodicAgent a, int t) {
                actions.add(l.getLastAction());
                states.add(l.getLastState());
            }

            @Override
            public void afterBody(SimulatedBody b, int t) {
                poses.add(agentBody.getGroundTruth().getData());
            }
        });
        assertTrue(actions.size() > 10, "the episode lasted " + actions.size() + " actions");
        assertTrue(actions.stream().distinct().count() > 1, "more than one action was tried");

        SimOutsideCommunication envBody = SimOutsideCommunication.of(STATIC);
        Environment env = LearningAgent.builder(EXP02, envBody).buildEnvironment(120);
        Environment.Reset r = env.reset(11L);
        assertEquals(states.get(0), r.observation().state());
        for (int t = 0; t < actions.size(); t++) {
            Environment.StepResult s = env.step(actions.get(t));
            assertEquals(poses.get(t), s.info().pose(), "pose after action " + t);
            if (t + 1 < actions.size()) {
                assertEquals(states.get(t + 1), s.observation().state(), "state after action " + t);
                assertFalse(s.done());
            } else {
                assertTrue(s.done());
                assertEquals(o.collided(), s.terminated());
                assertEquals(!o.collided(), s.truncated());
            }
        }
    }

    @Test
    void theObservationOffersSensorsSalienceWinnerAndState() {
        Environment env = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        Environment.Reset r = env.reset(3L);
        Environment.Observation o = r.observation();
        assertEquals(8, o.sonar().length);
        assertEquals(180, o.laser().length);
        assertNotNull(o.salience());
        assertEquals(8, o.salience().length);
        assertTrue(o.winner() >= -1 && o.winner() < 8);
        assertTrue(o.state() >= 0 && o.state() < env.stateCount());
        assertEquals(0, r.info().episode());
        assertEquals(0, r.info().actions());
        assertNotNull(r.info().pose());
        o.sonar()[0] = -1;
        assertTrue(o.sonar()[0] >= 0, "observations hand out copies");

        Environment sonarOnly = LearningAgent.builder(AgentSpec.thesis(false, StateMode.SONAR,
                ActionSet.NON_ATTENTIVE), SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        Environment.Observation s = sonarOnly.reset(3L).observation();
        assertNull(s.laser());
        assertNull(s.salience());
        assertEquals(-1, s.winner());
        assertEquals(8, s.sonar().length);
    }

    @Test
    void rewardsSeeTheStepAndEpisodesEndByCollisionOrTruncation() {
        List<RewardFunction.Step> seen = new ArrayList<>();
        RewardFunction r = step -> {
            seen.add(step);
            return step.collided() ? -10 : 1;
        };
        Environment env = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).rewards(r)
                .buildEnvironment(5);
        Environment.Reset start = env.reset(1L);
        Environment.StepResult s = null;
        for (int t = 0; t < 5; t++) {
            assertFalse(s != null && s.done());
            s = env.step(Action.DO_NOTHING); // standing still never collides
            assertEquals(1.0, s.reward());
        }
        assertTrue(s.truncated());
        assertFalse(s.terminated());
        assertEquals(5, s.info().actions());
        assertEquals(5, seen.size());
        assertEquals(start.observation().state(), seen.get(0).state());
        for (int t = 1; t < 5; t++) {
            assertEquals(seen.get(t - 1).nextState(), seen.get(t).state(), "the states chain");
        }
        Environment.StepResult last = s;
        assertThrows(IllegalStateException.class, () -> env.step(Action.DO_NOTHING), "after " + last);

        Environment far = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).rewards(r)
                .buildEnvironment(5000);
        far.reset(2L);
        far.reset(3L);
        Environment.StepResult f = null;
        for (int t = 0; t < 5000 && (f == null || !f.done()); t++) {
            f = far.step(Action.MOVE_FORWARD);
        }
        assertTrue(f.terminated(), "driving straight ahead in the static scene ends on a wall");
        assertEquals(-10.0, f.reward());
        assertTrue(f.info().collided());
        assertEquals(1, f.info().episode());
    }

    @Test
    void misuseIsRefusedLoudly() {
        Environment env = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(5);
        IllegalStateException before = assertThrows(IllegalStateException.class, () -> env.step(Action.DO_NOTHING));
        assertTrue(before.getMessage().contains("reset"), before.getMessage());
        env.reset(1L);
        IllegalArgumentException notInSet = assertThrows(IllegalArgumentException.class,
                () -> env.step(Action.TURN_LEFT));
        assertTrue(notInSet.getMessage().contains("TURN_LEFT"), notInSet.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(0));
    }

    @Test
    void theSameSeedsAndActionsGiveTheSameObservations() {
        List<double[]> a = trace();
        List<double[]> b = trace();
        assertEquals(a.size(), b.size());
        for (int i = 0; i < a.size(); i++) {
            assertArrayEquals(a.get(i), b.get(i), "observation " + i);
        }
    }

    private static List<double[]> trace() {
        Environment env = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(40);
        List<double[]> out = new ArrayList<>();
        for (long seed = 1; seed <= 2; seed++) {
            Environment.Observation o = env.reset(seed).observation();
            out.add(o.salience());
            for (int t = 0; t < 40; t++) {
                Environment.StepResult s = env.step(t % 3);
                out.add(s.observation().salience());
                out.add(new double[] {s.observation().state(), s.observation().winner(), s.reward()});
                if (s.done()) {
                    break;
                }
            }
        }
        return out;
    }

    /** The class comment's example, as written there: it type-checks and starts an episode. */
    @Test
    void theClassCommentsExampleRuns() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        Environment env = LearningAgent.builder(AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE), body)
                .buildEnvironment(700);
        Environment.Observation o = env.reset(1L).observation();
        Environment.StepResult r = env.step(Action.MOVE_FORWARD);
        assertEquals(8, o.sonar().length);
        assertEquals(1, r.info().actions());
    }
}
