package io.github.conaim.behavior;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.EpsilonSchedule;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.LinearEpsilonSchedule;
import io.github.conaim.learning.QLearning;
import io.github.conaim.learning.SplitMix64;
import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The whole learning loop of Figs. 7.2–7.3 on a toy body, run with the runner protocol of
 * {@link LearnerCodelet}: a robot in a corridor of 10 cells between two walls, facing one of
 * them. Its state is (cell, facing): 20 states. The wheel command moves it: equal positive speeds
 * one cell forward (leaving the corridor is a collision), unequal speeds turn it round, zero
 * speeds nothing. The best policy goes forward and turns at the walls: 0.95 reward per action.
 */
class LearningLoopTest {

    private static final int CELLS = 10;
    private static final int LIMIT = 100;

    @TempDir
    Path dir;

    /** The toy body, driven only through its two motors. */
    static final class Corridor {
        final BehaviorCodeletsTest.FakeMotor left = new BehaviorCodeletsTest.FakeMotor("left");
        final BehaviorCodeletsTest.FakeMotor right = new BehaviorCodeletsTest.FakeMotor("right");
        int x;
        int facing;
        boolean collided;

        void reset(int x, int facing) {
            this.x = x;
            this.facing = facing;
            collided = false;
            left.speed = 0;
            right.speed = 0;
        }

        void step() {
            double l = left.getSpeed();
            double r = right.getSpeed();
            if (l > 0 && l == r) {
                x += facing;
                collided = x < 0 || x >= CELLS;
            } else if (l != r) {
                facing = -facing;
            }
        }

        int state() {
            return 2 * x + (facing > 0 ? 1 : 0);
        }
    }

    /** A mind wired as in the thesis, around one Q table. */
    static final class Agent {
        final Mind mind = Mind.stepped(100);
        final Corridor body = new Corridor();
        final QLearning q;
        final LearnerCodelet learner;

        Agent(QLearning q) {
            this.q = q;
            MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
            MemoryObject action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
            WheelsContainer wheels = WheelsContainer.create(mind);
            Codelet sensing = new Codelet() {
                @Override public void accessMemoryObjects() { }
                @Override public void calculateActivation() { }
                @Override public void proc() {
                    state.setI(body.state());
                }
            };
            mind.insertCodelet(sensing, CyclePhase.SENSING);
            learner = new LearnerCodelet(q, ActionSet.NON_ATTENTIVE, ActionRewards.thesis());
            learner.addInput(state);
            learner.addOutput(action);
            mind.insertCodelet(learner, CyclePhase.LEARNING);
            for (BehaviorCodelet b : new BehaviorCodelet[] {new MoveForwardCodelet(), new TurnLeftCodelet(),
                    new TurnRightCodelet(), new DoNothingCodelet()}) {
                b.addInput(action);
                b.addOutput(wheels);
                mind.insertCodelet(b, CyclePhase.BEHAVIOR);
            }
            WheelsCommandCodelet motor = new WheelsCommandCodelet(body.left, body.right);
            motor.addInput(wheels);
            mind.insertCodelet(motor, CyclePhase.MOTOR);
        }

        /** One episode by the protocol; returns {reward, steps, collided ? 1 : 0}. */
        double[] episode(int k, long seed) {
            SplitMix64 start = new SplitMix64(seed * 7919 + k);
            body.reset(start.nextInt(CELLS), start.nextBoolean() ? 1 : -1);
            learner.beginEpisode(k);
            boolean collided = false;
            for (int t = 0; ; t++) {
                mind.step();
                body.step();
                if (body.collided) {
                    learner.endEpisodeTerminal();
                    collided = true;
                    break;
                }
                if (t + 1 == LIMIT) {
                    learner.endEpisodeTruncated();
                    mind.step();
                    break;
                }
            }
            assertFalse(learner.isEpisodeOpen());
            return new double[] {learner.getEpisodeReward(), learner.getEpisodeSteps(), collided ? 1 : 0};
        }

        void train(int from, int to, int episodes, long seed) {
            learner.setLearning(true);
            learner.setEpsilonSchedule(LinearEpsilonSchedule.thesis(episodes));
            for (int k = from; k < to; k++) {
                episode(k, seed);
            }
        }

        /** Greedy, frozen: the mean reward per run and how many runs collided. */
        double[] test(int runs, long seed) {
            learner.setLearning(false);
            learner.setEpsilonSchedule(EpsilonSchedule.constant(0.0));
            double reward = 0;
            int collisions = 0;
            for (int i = 0; i < runs; i++) {
                double[] r = episode(100_000 + i, seed);
                reward += r[0];
                collisions += (int) r[2];
            }
            return new double[] {reward / runs, collisions};
        }
    }

    @Test
    void trainedGreedyAgentSurvivesAndEarnsNearTheOptimum() {
        Agent untrained = new Agent(new QLearning(2 * CELLS, 4, 1));
        double[] before = untrained.test(20, 5);

        Agent agent = new Agent(new QLearning(2 * CELLS, 4, 1));
        agent.train(0, 300, 300, 5);
        double[] after = agent.test(20, 5);

        assertEquals(0, (int) after[1], "no trained test run collides");
        // 100 actions at best 0.95 each (9 forwards and a turn per length of the corridor)
        assertTrue(after[0] > 85, "mean test reward " + after[0]);
        assertTrue(before[1] > 10, "an untrained agent (ties broken at random) mostly collides: " + before[1]);
        assertTrue(after[0] > before[0] + 40, after[0] + " vs untrained " + before[0]);
        // at the wall, facing it, the table prefers a turn to the collision
        int atWall = 2 * (CELLS - 1) + 1;
        assertTrue(agent.q.getQ(atWall, 1) > agent.q.getQ(atWall, 0));
        // in the middle of the corridor, forward is best
        int middle = 2 * 4 + 1;
        assertEquals(0, agent.q.getBestAction(middle));
    }

    @Test
    void sameSeedGivesABitIdenticalTable() {
        Agent a = new Agent(new QLearning(2 * CELLS, 4, 9));
        Agent b = new Agent(new QLearning(2 * CELLS, 4, 9));
        a.train(0, 120, 120, 3);
        b.train(0, 120, 120, 3);
        assertTablesIdentical(a.q, b.q);
    }

    /** A checkpoint at an episode boundary (table + generator state) resumes to the same result. */
    @Test
    void resumingFromACheckpointEqualsAStraightRun() throws IOException {
        int episodes = 200;
        Agent straight = new Agent(new QLearning(2 * CELLS, 4, 21));
        straight.train(0, episodes, episodes, 8);

        Agent first = new Agent(new QLearning(2 * CELLS, 4, 21));
        first.train(0, 90, episodes, 8);
        Path table = dir.resolve("checkpoint.q");
        first.q.storeQ(table);
        long rng = first.q.getRandomState();

        Agent resumed = new Agent(new QLearning(2 * CELLS, 4, 12345)); // another seed: the state overrides it
        resumed.q.recoverQ(table);
        resumed.q.setRandomState(rng);
        resumed.train(90, episodes, episodes, 8);

        assertTablesIdentical(straight.q, resumed.q);
        assertEquals(straight.q.getRandomState(), resumed.q.getRandomState());
    }

    private static void assertTablesIdentical(QLearning a, QLearning b) {
        for (int s = 0; s < a.getStatesCount(); s++) {
            for (int k = 0; k < a.getActionsCount(); k++) {
                assertEquals(Double.doubleToRawLongBits(a.getQ(s, k)), Double.doubleToRawLongBits(b.getQ(s, k)),
                        "Q(" + s + ", " + k + ")");
            }
        }
    }

    @Test
    void theActionReachesTheBodyInTheSameCycle() {
        Agent a = new Agent(new QLearning(2 * CELLS, 4, 1));
        a.q.setEpsilon(0);
        a.q.setQ(1.0, 2 * 4 + 1, 0); // (cell 4, facing +): forward
        a.body.reset(4, 1);
        a.learner.beginEpisode(0);
        a.mind.step();
        assertEquals(Action.MOVE_FORWARD, a.learner.getLastAction());
        assertEquals(4.0, a.body.left.getSpeed());
        a.body.step();
        assertEquals(5, a.body.x);
    }
}
