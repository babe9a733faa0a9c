package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.SimulatedBody;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The episode protocol on a scripted body: endings, the final cycle, observers, counts. */
class EpisodeTest {

    /** A body that stands in open space and reports a collision after a given number of steps. */
    static final class ScriptedBody implements SimulatedBody, OutsideCommunication {
        final int collideAfter;
        int steps;
        double left;
        double right;

        ScriptedBody(int collideAfter) {
            this.collideAfter = collideAfter;
        }

        private Sensor<double[]> sensor(String name, double value, int n) {
            return new Sensor<>() {
                public double[] getData() {
                    double[] d = new double[n];
                    Arrays.fill(d, value);
                    return d;
                }

                public String getName() {
                    return name;
                }
            };
        }

        private Motor motor(String name, boolean isLeft) {
            return new Motor() {
                public void setSpeed(double s) {
                    if (isLeft) {
                        left = s;
                    } else {
                        right = s;
                    }
                }

                public double getSpeed() {
                    return isLeft ? left : right;
                }

                public String getName() {
                    return name;
                }
            };
        }

        public Sensor<double[]> getSonar() {
            return sensor("sonar", 1.0, 8);
        }

        public Sensor<double[]> getLaser() {
            return sensor("laser", 10.0, 180);
        }

        public Sensor<Pose> getGroundTruth() {
            return new Sensor<>() {
                public Pose getData() {
                    return new Pose(0.01 * steps, 0, 0);
                }

                public String getName() {
                    return "gt";
                }
            };
        }

        public Motor getLeftWheel() {
            return motor("left", true);
        }

        public Motor getRightWheel() {
            return motor("right", false);
        }

        public void reset(Pose start, long seed) {
            steps = 0;
        }

        public Pose resetRandom(long seed) {
            reset(new Pose(0, 0, 0), seed);
            return new Pose(0, 0, 0);
        }

        public boolean isCollided() {
            return steps >= collideAfter;
        }

        public boolean step() {
            steps++;
            return true;
        }

        public long getTimeMs() {
            return steps * 100L;
        }
    }

    private static LearningAgent agent(ScriptedBody body) {
        return LearningAgent.build(AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE), body, 7L);
    }

    @Test
    void aCollisionEndsTheEpisodeAtThatStepWithNoFinalCycle() {
        ScriptedBody body = new ScriptedBody(5);
        List<String> seen = new ArrayList<>();
        Episode.Outcome o = Episode.run(agent(body), body, 0, 700, new Episode.Observer() {
            public void afterMind(EpisodicAgent a, int t) {
                seen.add("m" + t);
            }

            public void afterBody(SimulatedBody b, int t) {
                seen.add("b" + t);
            }
        });
        assertTrue(o.collided());
        assertEquals(5, o.steps());
        assertEquals(5, o.cycles(), "the standard learner's terminal update needs no further cycle");
        assertEquals(List.of("m0", "b0", "m1", "b1", "m2", "b2", "m3", "b3", "m4", "b4"), seen);
        assertEquals(5, Arrays.stream(o.actionCounts()).sum());
        assertEquals(5, body.steps);
    }

    @Test
    void truncationRunsOneFinalMindCycleWithoutMovingTheBody() {
        ScriptedBody body = new ScriptedBody(Integer.MAX_VALUE);
        LearningAgent a = agent(body);
        Episode.Outcome o = Episode.run(a, body, 3, 4, Episode.Observer.NONE);
        assertFalse(o.collided());
        assertEquals(3, o.index());
        assertEquals(4, o.steps());
        assertEquals(5, o.cycles(), "4 actions and the truncation's final cycle");
        assertEquals(4, body.steps, "the final cycle does not step the body");
        assertFalse(a.learner().isEpisodeOpen());
        assertFalse(a.learner().isFinalCycleDue());
        // every one of the 4 actions was rewarded once: forward 1, turns 0.5, do nothing 0
        int[] n = o.actionCounts();
        assertEquals(n[0] * 1.0 + (n[1] + n[2]) * 0.5, o.reward(), 1e-12);
    }

    @Test
    void episodesFollowOneAnotherOnOneAgent() {
        ScriptedBody body = new ScriptedBody(3);
        LearningAgent a = agent(body);
        for (int k = 0; k < 3; k++) {
            body.reset(null, 0);
            Episode.Outcome o = Episode.run(a, body, k, 10, Episode.Observer.NONE);
            assertEquals(k, o.index());
            assertEquals(3, o.steps());
        }
    }

    @Test
    void aClosedEpisodeRefusesMoreCyclesAndAnOpenOneHasNoOutcome() {
        ScriptedBody body = new ScriptedBody(Integer.MAX_VALUE);
        Episode e = Episode.begin(agent(body), body, 0, 2, Episode.Observer.NONE);
        assertThrows(IllegalStateException.class, e::outcome);
        assertTrue(e.cycle());
        assertFalse(e.cycle());
        assertTrue(e.isOver());
        assertThrows(IllegalStateException.class, e::cycle);
        assertThrows(IllegalArgumentException.class, () -> Episode.begin(agent(body), body, 0, 0, Episode.Observer.NONE));
    }

    @Test
    void abortClosesTheEpisodeWithoutSteppingTheBody() {
        ScriptedBody body = new ScriptedBody(Integer.MAX_VALUE);
        LearningAgent a = agent(body);
        Episode e = Episode.begin(a, body, 0, 100, Episode.Observer.NONE);
        e.cycle();
        e.abort();
        assertTrue(e.isOver());
        assertEquals(1, body.steps);
        assertFalse(a.learner().isEpisodeOpen());
        Episode.run(a, body, 1, 2, Episode.Observer.NONE); // the next one opens cleanly
    }
}
