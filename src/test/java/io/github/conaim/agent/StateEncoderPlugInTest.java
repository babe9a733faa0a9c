package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateEncoder;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** Encoders of one's own and the built-in attentional ones, through AgentSpec, the builder and Environment. */
class StateEncoderPlugInTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");

    /** The index of the nearest range reading: 8 states, computed here from the observation. */
    private static final StateEncoder.Factory NEAREST = shape -> new StateEncoder() {
        @Override
        public Set<Input> inputs() {
            return Set.of(Input.SONAR);
        }

        @Override
        public int stateCount() {
            return shape.sonarCount();
        }

        @Override
        public int encode(Readings r) {
            return nearest(r.sonar());
        }
    };

    private static int nearest(double[] v) {
        int best = 0;
        for (int i = 1; i < v.length; i++) {
            if (v[i] < v[best]) {
                best = i;
            }
        }
        return best;
    }

    @Test
    void anEncoderOfOnesOwnDrivesTheEnvironmentsState() {
        AgentSpec spec = AgentSpec.thesis(false, NEAREST, ActionSet.NON_ATTENTIVE);
        Environment env = LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(200);
        assertEquals(8, env.stateCount());
        Environment.Observation o = env.reset(3L).observation();
        int steps = 0;
        Environment.StepResult r;
        do {
            assertEquals(nearest(o.sonar()), o.state());
            r = env.step(steps % 3 == 0 ? Action.TURN_LEFT : Action.MOVE_FORWARD);
            o = r.observation();
            steps++;
        } while (!r.done());
        assertEquals(nearest(o.sonar()), o.state());
        assertTrue(steps > 5);
    }

    /** Whether any bumper segment touches: an encoder that reads a sense by name. */
    private static final StateEncoder.Factory TOUCHING = shape -> new StateEncoder() {
        @Override
        public Set<Input> inputs() {
            return Set.of();
        }

        @Override
        public Set<String> senses() {
            return Set.of("touch");
        }

        @Override
        public int stateCount() {
            return 2;
        }

        @Override
        public int encode(Readings r) {
            for (boolean c : ((BumperReading) r.sense("touch")).inContact()) {
                if (c) {
                    return 1;
                }
            }
            return 0;
        }
    };

    @Test
    void anEncoderReadsASenseByName() {
        AgentSpec spec = AgentSpec.thesis(false, TOUCHING, ActionSet.NON_ATTENTIVE).withSenses(new Sense.Touch());
        Environment env = LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(500);
        assertEquals(2, env.stateCount());
        assertEquals(0, env.reset(3L).observation().state(), "no contact at a start pose");
        Environment.StepResult r;
        int steps = 0;
        do {
            r = env.step(Action.MOVE_FORWARD);
            steps++;
            if (!r.done()) {
                assertEquals(0, r.observation().state(), "step " + steps);
            }
        } while (!r.done());
        assertTrue(r.terminated() && r.info().collided(), "driving ahead ends at a wall");
        assertEquals(1, r.observation().state(), "the bumper touches at the collision");

        AgentSpec without = AgentSpec.thesis(false, TOUCHING, ActionSet.NON_ATTENTIVE);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.build(without, SimOutsideCommunication.of(STATIC), 1L));
        assertTrue(e.getMessage().contains("no sense touch"), e.getMessage());
    }

    @Test
    void anEncoderOfOnesOwnSizesTheLearnersTable() {
        LearningAgent agent = LearningAgent.build(AgentSpec.thesis(false, NEAREST, ActionSet.NON_ATTENTIVE),
                SimOutsideCommunication.of(STATIC), 1L);
        assertEquals(8, agent.q().getStatesCount());
    }

    /** The focus state read back from the environment's own observation: winner (8 for none) + 9 × level ahead. */
    @Test
    void theFocusEncoderSeesTheWinnerAndTheClearanceAhead() {
        AgentSpec spec = AgentSpec.thesis(true, StateMode.FOCUS, ActionSet.KEEP_AWAY);
        Environment env = LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(300);
        assertEquals(45, env.stateCount());
        Environment.Observation o = env.reset(5L).observation();
        Environment.StepResult r;
        int checked = 0;
        do {
            double[] s = o.sonar();
            double ahead = Math.min(Math.min(s[2], s[3]), Math.min(s[4], s[5])); // 1 m range: normalised already
            int level = Math.min(4, (int) Math.floor(Math.min(1, ahead) / 0.2 + 1e-9));
            int w = o.winner() < 0 ? 8 : o.winner();
            assertEquals(w + 9 * level, o.state());
            checked++;
            r = env.step(Action.MOVE_FORWARD);
            o = r.observation();
        } while (!r.done());
        assertTrue(checked > 3);
    }

    /** A non-attentive agent has no salience map or winner: an encoder that reads them is refused by name. */
    @Test
    void anEncoderThatNeedsAttentionIsRefusedWithoutIt() {
        assertThrows(IllegalArgumentException.class,
                () -> AgentSpec.thesis(false, StateMode.FOCUS, ActionSet.NON_ATTENTIVE));
        StateEncoder.Factory winnerOnly = shape -> new StateEncoder() {
            public Set<Input> inputs() {
                return Set.of(Input.WINNER);
            }

            public int stateCount() {
                return 9;
            }

            public int encode(Readings r) {
                return r.winner() + 1;
            }
        };
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> LearningAgent.build(
                AgentSpec.thesis(false, winnerOnly, ActionSet.NON_ATTENTIVE), SimOutsideCommunication.of(STATIC), 1L));
        assertTrue(e.getMessage().contains("non-attentive"), e.getMessage());
    }

    /**
     * Beyond the thesis: the novelty term pays once per new 0.25 m cell. Driving forward from a
     * start, each step's reward is 1, plus the bonus exactly when the pose entered a new cell.
     */
    @Test
    void noveltyPaysOncePerNewCell() {
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE)
                .withRewards(AgentSpec.Rewards.THESIS.withNovelty(2.0));
        Environment env = LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(400);
        java.util.Set<Long> cells = new java.util.HashSet<>();
        env.reset(2L);
        int bonuses = 0;
        Environment.StepResult r;
        do {
            r = env.step(Action.TURN_LEFT);
            Pose p = r.info().pose();
            boolean fresh = cells.add(((long) Math.floor(p.x() / 0.25) << 32) ^ ((long) Math.floor(p.y() / 0.25) & 0xffffffffL));
            double expected = r.terminated() ? 0.0 : 0.5 + (fresh ? 2.0 : 0.0);
            assertEquals(expected, r.reward(), 1e-12);
            bonuses += fresh && !r.terminated() ? 1 : 0;
        } while (!r.done());
        assertTrue(bonuses >= 1);
        assertTrue(bonuses < r.info().actions(), "turning on the spot enters few cells");
    }
}
