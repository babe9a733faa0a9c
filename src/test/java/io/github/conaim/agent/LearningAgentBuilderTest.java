package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.behavior.FixedWheelsBehaviorCodelet;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.DifferentialDrive;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class LearningAgentBuilderTest {

    /** A user's own action: reverse, rewarded as driving. */
    enum Reverse implements Action {
        BACK_UP;

        @Override
        public Motion motion() {
            return Motion.FORWARD;
        }
    }

    /**
     * A body with five range sensors and two wheels, nothing else: it reads 0.1 m ahead and 1 m
     * elsewhere, and records the wheel speeds it is given.
     */
    static class FiveRangeBody implements SimulatedBody, SonarArray {
        final List<double[]> commands = new ArrayList<>();
        private final Wheel left = new Wheel();
        private final Wheel right = new Wheel();
        private long time;

        @Override
        public Sensor<double[]> getSonar() {
            return new Sensor<>() {
                @Override
                public double[] getData() {
                    return new double[] {1, 1, 0.1, 1, 1};
                }

                @Override
                public String getName() {
                    return "five";
                }
            };
        }

        @Override
        public double[] getSonarBearings() {
            return new double[] {Math.PI / 2, Math.PI / 4, 0, -Math.PI / 4, -Math.PI / 2};
        }

        @Override
        public Motor getLeftWheel() {
            return left;
        }

        @Override
        public Motor getRightWheel() {
            return right;
        }

        @Override
        public void reset(Pose start, long seed) {
            time = 0;
        }

        @Override
        public Pose resetRandom(long seed) {
            reset(null, seed);
            return new Pose(0, 0, 0);
        }

        @Override
        public boolean isCollided() {
            return false;
        }

        @Override
        public boolean step() {
            commands.add(new double[] {left.speed, right.speed});
            time += 100;
            return true;
        }

        @Override
        public long getTimeMs() {
            return time;
        }

        static final class Wheel implements Motor {
            double speed;

            @Override
            public void setSpeed(double s) {
                speed = s;
            }

            @Override
            public double getSpeed() {
                return speed;
            }

            @Override
            public String getName() {
                return "wheel";
            }
        }
    }

    @Test
    void anActionOfOnesOwnRunsWithTheBehaviourGivenToTheBuilder() {
        ActionSet actions = ActionSet.of(Reverse.BACK_UP, Action.DO_NOTHING);
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, actions);
        FiveRangeBody body = new FiveRangeBody();
        List<RewardFunction.Step> steps = new ArrayList<>();
        LearningAgent agent = LearningAgent.builder(spec, body).seed(3L)
                .rewards(s -> {
                    steps.add(s);
                    return s.action() == Reverse.BACK_UP ? 1 : 0;
                })
                .behaviour(Reverse.BACK_UP, (sp, senses) -> new FixedWheelsBehaviorCodelet(Reverse.BACK_UP,
                        new WheelCommand(-3, -3)))
                .build();
        agent.learner().setEpsilonSchedule(null);
        agent.q().setEpsilon(0.0);
        // five sensors, 5 levels each: the state space is 5^5, and the body always shows one state,
        // levels (4, 4, 0, 4, 4) of eq. 7.1 with index 0 the least significant digit
        int state = 4 + 4 * 5 + 0 * 25 + 4 * 125 + 4 * 625;
        agent.q().setQ(1.0, state, 0); // reverse is greedy there
        Episode.Outcome o = Episode.run(agent, body, 0, 4, Episode.Observer.NONE);
        assertEquals(4, o.steps());
        assertEquals(4, body.commands.size());
        for (double[] c : body.commands) {
            assertEquals(-3.0, c[0]);
            assertEquals(-3.0, c[1]);
        }
        assertEquals(5 * 5 * 5 * 5 * 5, agent.q().getStatesCount());
        assertTrue(steps.size() >= 3, "rewarded steps: " + steps.size());
        for (RewardFunction.Step s : steps) {
            assertEquals(Reverse.BACK_UP, s.action());
            assertEquals(state, s.state());
            assertTrue(s.nextState() == state || s.nextState() == RewardFunction.Step.NONE, s.toString());
        }
        assertEquals(1.0 * steps.size(), o.reward());
    }

    @Test
    void theThesisRewardsClassAnActionOfOnesOwnByItsMotion() {
        ActionRewards r = ActionRewards.thesis();
        assertEquals(1.0, r.reward(Reverse.BACK_UP, false));
        assertEquals(0.0, r.reward(Reverse.BACK_UP, true));
        assertEquals(1.0, r.reward(new RewardFunction.Step(Reverse.BACK_UP, 0, 1, false)));
    }

    @Test
    void whatIsMissingIsNamed() {
        FiveRangeBody body = new FiveRangeBody();
        IllegalArgumentException noBehaviour = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.build(AgentSpec.thesis(false, StateMode.SONAR,
                        ActionSet.of(Reverse.BACK_UP, Action.DO_NOTHING)), body, 1L));
        assertTrue(noBehaviour.getMessage().contains("BACK_UP") && noBehaviour.getMessage().contains("behaviour"),
                noBehaviour.getMessage());

        IllegalArgumentException noLaser = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.build(AgentSpec.thesis(true, StateMode.SONAR, ActionSet.NON_ATTENTIVE), body, 1L));
        assertTrue(noLaser.getMessage().contains("LaserScanner"), noLaser.getMessage());

        DifferentialDrive wheelsOnly = body;
        IllegalArgumentException noPose = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.build(AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE),
                        wheelsOnly, 1L));
        assertTrue(noPose.getMessage().contains("PoseSensor"), noPose.getMessage());

        IllegalArgumentException wrongBehaviour = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.builder(AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE), body)
                        .behaviour(Action.TURN_LEFT, (s, senses) -> new FixedWheelsBehaviorCodelet(Action.TURN_RIGHT,
                                new WheelCommand(1, 0)))
                        .build());
        assertTrue(wrongBehaviour.getMessage().contains("TURN_LEFT"), wrongBehaviour.getMessage());
    }

    @Test
    void actionSetsRefuseRepeatedNames() {
        Action twin = new Action() {
            @Override
            public String name() {
                return "MOVE_FORWARD";
            }

            @Override
            public Motion motion() {
                return Motion.FORWARD;
            }
        };
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ActionSet.of(Action.MOVE_FORWARD, twin));
        assertTrue(e.getMessage().contains("MOVE_FORWARD"), e.getMessage());
        assertEquals(1, ActionSet.of(Action.DO_NOTHING, Reverse.BACK_UP).indexOf("BACK_UP"));
        assertEquals(-1, ActionSet.NON_ATTENTIVE.indexOf(Reverse.BACK_UP));
    }

    @Test
    void thePiagetianAndValidationAgentsAreConfigurationsOfTheBuilder() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("validation"));
        LookingAgent looking = LearningAgent.builder(AgentSpec.thesis(true, StateMode.SALIENCE,
                ActionSet.GO_TO_SALIENCE), body).buildLooking(new WheelCommand(0, 0));
        assertEquals(null, looking.learner());
        assertTrue(looking.mind().getSteppedOrder().stream()
                .noneMatch(c -> c.getName() != null && c.getName().contains("GroundTruth")),
                "the validation robot of Fig. 6.7 reads no pose");
        Episode.Outcome o = Episode.run(looking, body, 0, 20, Episode.Observer.NONE);
        assertEquals(20, o.steps());
        assertEquals(0.0, o.reward());
        assertTrue(looking.attention().winner() >= -1);
        assertThrows(IllegalArgumentException.class, () -> LearningAgent.builder(AgentSpec.thesis(false,
                StateMode.SONAR, ActionSet.NON_ATTENTIVE), body).buildLooking(new WheelCommand(0, 0)));
    }
}
