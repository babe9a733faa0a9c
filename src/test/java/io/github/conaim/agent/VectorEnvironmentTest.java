package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class VectorEnvironmentTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");
    private static final AgentSpec EXP02 = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);

    private static Environment exp02(int maxActions) {
        return LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(maxActions);
    }

    /** A few hundred steps of 4 environments (collisions and truncations among them), as a list of steps. */
    private static List<VectorEnvironment.StepResult> run(int threads, int steps) {
        List<VectorEnvironment.StepResult> out = new ArrayList<>();
        try (VectorEnvironment v = VectorEnvironment.of(4, threads, i -> exp02(40))) {
            assertEquals(threads, v.threads());
            VectorEnvironment.Reset r = v.reset(11);
            out.add(new VectorEnvironment.StepResult(r.observations(), new double[4], new boolean[4], new boolean[4],
                    r.infos(), List.of(), List.of()));
            Random actions = new Random(5);
            for (int t = 0; t < steps; t++) {
                int[] a = new int[4];
                for (int i = 0; i < 4; i++) {
                    a[i] = actions.nextInt(3);
                }
                out.add(v.step(a));
            }
        }
        return out;
    }

    @Test
    void theResultsAreBitIdenticalWhateverTheNumberOfThreads() {
        List<VectorEnvironment.StepResult> one = run(1, 300);
        int terminated = 0;
        int truncated = 0;
        for (VectorEnvironment.StepResult s : one) {
            for (int i = 0; i < s.size(); i++) {
                terminated += s.terminated()[i] ? 1 : 0;
                truncated += s.truncated()[i] ? 1 : 0;
            }
        }
        assertTrue(terminated > 0 && truncated > 0, "the run crosses both endings: " + terminated + " collisions, "
                + truncated + " truncations");
        for (int threads : new int[] {2, 4}) {
            List<VectorEnvironment.StepResult> other = run(threads, 300);
            assertEquals(one.size(), other.size());
            for (int t = 0; t < one.size(); t++) {
                VectorEnvironment.StepResult a = one.get(t);
                VectorEnvironment.StepResult b = other.get(t);
                for (int i = 0; i < 4; i++) {
                    String where = threads + " threads, step " + t + ", environment " + i;
                    Environment.Observation x = a.observations().get(i);
                    Environment.Observation y = b.observations().get(i);
                    assertArrayEquals(x.sonar(), y.sonar(), where);
                    assertArrayEquals(x.laser(), y.laser(), where);
                    assertArrayEquals(x.salience(), y.salience(), where);
                    assertEquals(x.winner(), y.winner(), where);
                    assertEquals(x.state(), y.state(), where);
                    assertEquals(Double.doubleToRawLongBits(a.reward(i)), Double.doubleToRawLongBits(b.reward(i)), where);
                    assertEquals(a.infos().get(i), b.infos().get(i), where);
                }
                assertArrayEquals(a.terminated(), b.terminated());
                assertArrayEquals(a.truncated(), b.truncated());
                assertEquals(a.finalObservations(), b.finalObservations(), "step " + t);
                assertEquals(a.finalInfos(), b.finalInfos(), "step " + t);
                assertEquals(a, b, "step " + t);
            }
        }
    }

    /**
     * Environment i of a vector environment is environment i alone, seeded with {@code seeds(seed, N)[i]}
     * and reset without a seed when its episode ends; the ending step's observation is the final one.
     */
    @Test
    void anEndedEpisodeIsResetInTheSameStepAndItsLastObservationReportedAsFinal() {
        long[] seeds = VectorEnvironment.seeds(21, 2);
        SplittableRandom derive = new SplittableRandom(21);
        assertEquals(derive.nextLong(), seeds[0]);
        assertEquals(derive.nextLong(), seeds[1]);

        Environment alone = exp02(6);
        Environment.Reset start = alone.reset(seeds[1]);
        List<Environment.StepResult> steps = new ArrayList<>();
        for (int t = 0; t < 6; t++) {
            steps.add(alone.step(2)); // DO_NOTHING: the sixth step is truncated
        }
        Environment.Reset next = alone.reset();
        assertEquals(new SplittableRandom(seeds[1]).nextLong(), next.info().seed());

        try (VectorEnvironment v = VectorEnvironment.of(2, 2, i -> exp02(6))) {
            VectorEnvironment.Reset r = v.reset(21);
            assertEquals(start.observation(), r.observations().get(1));
            assertEquals(start.info(), r.infos().get(1));
            for (int t = 0; t < 5; t++) {
                VectorEnvironment.StepResult s = v.step(new int[] {2, 2});
                assertEquals(steps.get(t).observation(), s.observations().get(1), "step " + t);
                assertFalse(s.done(1));
                assertNull(s.finalObservations().get(1));
                assertNull(s.finalInfos().get(1));
            }
            VectorEnvironment.StepResult end = v.step(new int[] {2, 2});
            assertTrue(end.truncated()[1]);
            assertFalse(end.terminated()[1]);
            assertTrue(end.done(0) && end.done(1), "both reached the action limit");
            assertEquals(steps.get(5).reward(), end.reward(1));
            assertEquals(steps.get(5).observation(), end.finalObservations().get(1), "the episode's last observation");
            assertEquals(steps.get(5).info(), end.finalInfos().get(1));
            assertEquals(6, end.finalInfos().get(1).actions());
            assertEquals(next.observation(), end.observations().get(1), "the next episode's first observation");
            assertEquals(next.info(), end.infos().get(1));
            assertEquals(1, end.infos().get(1).episode());
            assertEquals(0, end.infos().get(1).actions());
            assertEquals(2, v.step(new int[] {0, 0}).infos().get(1).episode() + 1, "the new episode goes on");
        }
    }

    @Test
    void aCollisionTerminatesAndTheEnvironmentStartsAgain() {
        try (VectorEnvironment v = VectorEnvironment.of(1, i -> exp02(5000))) {
            v.reset(3);
            VectorEnvironment.StepResult s = null;
            for (int t = 0; t < 5000 && (s == null || !s.done(0)); t++) {
                s = v.step(new int[] {0}); // straight ahead, into a wall
            }
            assertTrue(s.terminated()[0], "driving ahead ends on a wall");
            assertTrue(s.finalInfos().get(0).collided());
            assertFalse(s.infos().get(0).collided(), "the reported info is the new episode's");
            assertEquals(0, s.infos().get(0).actions());
            long first = VectorEnvironment.seeds(3, 1)[0];
            assertEquals(new SplittableRandom(3).nextLong(), first);
            Environment alone = exp02(5000);
            alone.reset(first);
            Environment.StepResult last;
            do {
                last = alone.step(0);
            } while (!last.done());
            assertEquals(last.observation(), s.finalObservations().get(0), "the colliding step's observation");
            assertEquals(last.info(), s.finalInfos().get(0));
            assertEquals(last.reward(), s.reward(0));
            assertEquals(alone.reset().observation(), s.observations().get(0), "the next episode's first");
            assertEquals(first, s.finalInfos().get(0).seed());
            assertEquals(new SplittableRandom(first).nextLong(), s.infos().get(0).seed(),
                    "the new episode's seed is the next of the generator the environment's seeded reset made");
        }
    }

    @Test
    void misuseFailsLoudly() {
        assertThrows(IllegalArgumentException.class, () -> VectorEnvironment.of(0, i -> exp02(5)));
        assertThrows(IllegalArgumentException.class, () -> VectorEnvironment.of(2, 0, i -> exp02(5)));
        Environment one = exp02(5);
        IllegalArgumentException twice = assertThrows(IllegalArgumentException.class,
                () -> VectorEnvironment.of(2, i -> one));
        assertTrue(twice.getMessage().contains("one environment for 0 and 1"), twice.getMessage());
        SimOutsideCommunication body = SimOutsideCommunication.of(STATIC);
        IllegalArgumentException shared = assertThrows(IllegalArgumentException.class,
                () -> VectorEnvironment.of(2, i -> LearningAgent.builder(EXP02, body).buildEnvironment(5)));
        assertTrue(shared.getMessage().contains("share one body"), shared.getMessage());
        IllegalArgumentException differ = assertThrows(IllegalArgumentException.class,
                () -> VectorEnvironment.of(2, i -> i == 0 ? exp02(5) : LearningAgent.builder(
                        AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE),
                        SimOutsideCommunication.of(STATIC)).buildEnvironment(5)));
        assertTrue(differ.getMessage().contains("differ"), differ.getMessage());

        VectorEnvironment v = VectorEnvironment.of(3, 2, i -> exp02(5));
        IllegalStateException early = assertThrows(IllegalStateException.class, () -> v.step(new int[3]));
        assertTrue(early.getMessage().contains("reset"), early.getMessage());
        v.reset(1);
        IllegalArgumentException length = assertThrows(IllegalArgumentException.class, () -> v.step(new int[2]));
        assertTrue(length.getMessage().contains("one action per environment: 3, got 2"), length.getMessage());
        IllegalArgumentException range = assertThrows(IllegalArgumentException.class,
                () -> v.step(new int[] {0, 3, 0}));
        assertTrue(range.getMessage().contains("environment 1's action 3"), range.getMessage());
        assertEquals(3, v.step(new int[] {0, 1, 2}).size(), "a refused step stepped nothing and spoiled nothing");
        assertFalse(v.poolTerminated());
        v.close();
        assertTrue(v.poolTerminated(), "close shuts the pool down");
        v.close();
        assertTrue(v.isClosed());
        IllegalStateException closed = assertThrows(IllegalStateException.class, () -> v.step(new int[3]));
        assertTrue(closed.getMessage().contains("closed"), closed.getMessage());
        assertThrows(IllegalStateException.class, () -> v.reset(1));
        assertThrows(IllegalStateException.class, v::reset);
        assertThrows(IllegalStateException.class, () -> v.render(0));
    }

    @Test
    void aFailingEnvironmentsExceptionIsRethrownAndTheVectorMustBeResetAfterIt() {
        List<Environment> built = new ArrayList<>();
        VectorEnvironment v = VectorEnvironment.of(2, 2, i -> {
            Environment e = exp02(50);
            built.add(e);
            return e;
        });
        v.reset(1);
        built.get(1).close(); // environment 1 fails at its next step
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> v.step(new int[] {0, 0}));
        assertTrue(e.getMessage().contains("the environment is closed"), e.getMessage());
        IllegalStateException after = assertThrows(IllegalStateException.class, () -> v.step(new int[] {0, 0}));
        assertTrue(after.getMessage().contains("a previous step failed"), after.getMessage());
        v.close();
    }

    @Test
    void aBadIndexOrCountIsNamedInOurOwnWords() {
        assertEquals("count must not be negative, got -1", org.junit.jupiter.api.Assertions.assertThrows(
                IllegalArgumentException.class, () -> VectorEnvironment.seeds(1, -1)).getMessage());
        assertEquals(0, VectorEnvironment.seeds(1, 0).length);
        try (VectorEnvironment v = VectorEnvironment.of(1, 1, i -> exp02(5))) {
            assertEquals("environment -1 does not exist: the indices are 0 to 0", org.junit.jupiter.api.Assertions
                    .assertThrows(IllegalArgumentException.class, () -> v.render(-1)).getMessage());
            assertEquals("environment 1 does not exist: the indices are 0 to 0", org.junit.jupiter.api.Assertions
                    .assertThrows(IllegalArgumentException.class, () -> v.render(1, java.nio.file.Path.of("x.png")))
                    .getMessage());
        }
    }
}
