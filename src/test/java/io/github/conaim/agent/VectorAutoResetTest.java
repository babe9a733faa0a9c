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
import org.junit.jupiter.api.Test;

/**
 * The three auto-reset modes against Gymnasium 1.x's documented semantics, worked by hand on
 * environments that stand still (no collision) and truncate after 2 (environment 0) or 3
 * (environment 1) actions.
 */
class VectorAutoResetTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");
    private static final AgentSpec EXP02 = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
    private static final int STAND = 2;
    private static final int[] STANDS = {STAND, STAND};

    private static Environment exp02(int maxActions) {
        return LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(maxActions);
    }

    private static VectorEnvironment twoStanding(AutoReset mode) {
        return VectorEnvironment.of(2, 1, mode, i -> exp02(i == 0 ? 2 : 3));
    }

    /** Environment 0 as it goes alone: seeded as the vector seeds it, two steps, then a seedless reset. */
    private static List<Object> alone() {
        Environment e = exp02(2);
        long seed = VectorEnvironment.seeds(7, 2)[0];
        List<Object> out = new ArrayList<>();
        out.add(e.reset(seed));
        out.add(e.step(STAND));
        out.add(e.step(STAND));
        out.add(e.reset());
        out.add(e.step(STAND));
        return out;
    }

    @Test
    void nextStepReturnsTheEndingStepItselfAndResetsAtTheNextStepWithRewardZero() {
        List<Object> alone = alone();
        try (VectorEnvironment v = twoStanding(AutoReset.NEXT_STEP)) {
            assertEquals("NEXT_STEP", v.metadata().get("autoreset_mode"));
            v.reset(7);
            VectorEnvironment.StepResult s1 = v.step(STANDS);
            assertEquals(((Environment.StepResult) alone.get(1)).observation(), s1.observations().get(0));
            VectorEnvironment.StepResult s2 = v.step(STANDS);
            Environment.StepResult ending = (Environment.StepResult) alone.get(2);
            assertTrue(s2.truncated()[0]);
            assertEquals(ending.observation(), s2.observations().get(0), "the ending step's own observation");
            assertEquals(ending.info(), s2.infos().get(0));
            assertEquals(ending.reward(), s2.reward(0), 0.0);
            assertNull(s2.finalObservations().get(0), "no final observation in next-step mode");
            VectorEnvironment.StepResult s3 = v.step(new int[] {0, STAND}); // environment 0's action is ignored
            Environment.Reset reset = (Environment.Reset) alone.get(3);
            assertEquals(reset.observation(), s3.observations().get(0), "the reset's first observation");
            assertEquals(reset.info(), s3.infos().get(0));
            assertEquals(0.0, s3.reward(0), 0.0);
            assertFalse(s3.terminated()[0]);
            assertFalse(s3.truncated()[0]);
            assertTrue(s3.truncated()[1], "environment 1 ends at its third action");
            VectorEnvironment.StepResult s4 = v.step(STANDS);
            assertEquals(((Environment.StepResult) alone.get(4)).observation(), s4.observations().get(0));
            assertEquals(1, s4.infos().get(0).actions());
            assertEquals(0, s4.infos().get(1).actions(), "environment 1 is being reset");
            assertEquals(0.0, s4.reward(1), 0.0);
        }
    }

    @Test
    void sameStepResetsInTheEndingStepAndReportsItsObservationAsFinal() {
        List<Object> alone = alone();
        try (VectorEnvironment v = twoStanding(AutoReset.SAME_STEP)) {
            assertEquals("SAME_STEP", v.metadata().get("autoreset_mode"));
            v.reset(7);
            v.step(STANDS);
            VectorEnvironment.StepResult s2 = v.step(STANDS);
            Environment.StepResult ending = (Environment.StepResult) alone.get(2);
            Environment.Reset reset = (Environment.Reset) alone.get(3);
            assertTrue(s2.truncated()[0]);
            assertEquals(ending.reward(), s2.reward(0), 0.0);
            assertEquals(reset.observation(), s2.observations().get(0), "already the next episode's first");
            assertEquals(reset.info(), s2.infos().get(0));
            assertEquals(ending.observation(), s2.finalObservations().get(0));
            assertEquals(ending.info(), s2.finalInfos().get(0));
            assertNull(s2.finalObservations().get(1));
            VectorEnvironment.StepResult s3 = v.step(STANDS);
            assertEquals(((Environment.StepResult) alone.get(4)).observation(), s3.observations().get(0));
        }
    }

    @Test
    void disabledResetsNothingRefusesToStepAnEndedEpisodeAndResetsByMask() {
        List<Object> alone = alone();
        try (VectorEnvironment v = twoStanding(AutoReset.DISABLED)) {
            v.reset(7);
            v.step(STANDS);
            VectorEnvironment.StepResult s2 = v.step(STANDS);
            Environment.StepResult ending = (Environment.StepResult) alone.get(2);
            assertTrue(s2.truncated()[0]);
            assertEquals(ending.observation(), s2.observations().get(0), "nothing reset");
            assertNull(s2.finalObservations().get(0));
            IllegalStateException e = assertThrows(IllegalStateException.class, () -> v.step(STANDS));
            assertTrue(e.getMessage().contains("environment 0"), e.getMessage());
            VectorEnvironment.Reset r = v.reset(new boolean[] {true, false});
            assertEquals(((Environment.Reset) alone.get(3)).observation(), r.observations().get(0));
            assertEquals(s2.observations().get(1), r.observations().get(1), "environment 1 keeps its episode");
            VectorEnvironment.StepResult s3 = v.step(STANDS);
            assertEquals(((Environment.StepResult) alone.get(4)).observation(), s3.observations().get(0));
            assertTrue(s3.truncated()[1], "environment 1 was not stepped by the refused call: this is its third action");
            assertThrows(IllegalArgumentException.class, () -> v.reset(new boolean[] {true}));
        }
        try (VectorEnvironment fresh = twoStanding(AutoReset.DISABLED)) {
            assertThrows(IllegalStateException.class, () -> fresh.reset(new boolean[] {true, false}),
                    "an environment never reset must be selected");
        }
    }

    /** 50 random steps of 4 environments with truncations (and collisions), as numbers, in one mode. */
    private static List<String> run(AutoReset mode, int threads, boolean batched) {
        return run(mode, threads, batched, false);
    }

    private static List<String> run(AutoReset mode, int threads, boolean batched, boolean wrapped) {
        List<String> out = new ArrayList<>();
        try (VectorEnvironment v = VectorEnvironment.of(4, threads, mode,
                i -> wrapped ? new TimeLimit(exp02(12), 1000) : exp02(12))) {
            VectorBatch b = v.newBatch();
            if (batched) {
                v.resetInto(11, b);
            } else {
                v.reset(11);
            }
            Random r = new Random(5);
            boolean[] over = new boolean[4];
            for (int t = 0; t < 50; t++) {
                if (mode == AutoReset.DISABLED) {
                    boolean any = false;
                    for (boolean o : over) {
                        any |= o;
                    }
                    if (any) {
                        out.add("reset " + v.reset(over.clone()).observations());
                    }
                }
                int[] a = new int[4];
                for (int i = 0; i < 4; i++) {
                    a[i] = r.nextInt(2);
                }
                StringBuilder line = new StringBuilder();
                if (batched) {
                    v.stepInto(a, b);
                    for (int i = 0; i < 4; i++) {
                        line.append(java.util.Arrays.toString(b.observations()[i])).append(b.rewards()[i])
                                .append(b.terminated()[i]).append(b.truncated()[i]).append(b.hasFinal()[i]);
                        if (b.hasFinal()[i]) {
                            line.append(java.util.Arrays.toString(b.finalObservations()[i]));
                        }
                        over[i] = b.terminated()[i] || b.truncated()[i];
                    }
                } else {
                    VectorEnvironment.StepResult s = v.step(a);
                    ObservationSpace space = v.observationSpace();
                    for (int i = 0; i < 4; i++) {
                        line.append(java.util.Arrays.toString(space.flatten(s.observations().get(i))))
                                .append(s.reward(i)).append(s.terminated()[i]).append(s.truncated()[i])
                                .append(s.finalObservations().get(i) != null);
                        if (s.finalObservations().get(i) != null) {
                            line.append(java.util.Arrays.toString(space.flatten(s.finalObservations().get(i))));
                        }
                        over[i] = s.done(i);
                    }
                }
                out.add(line.toString());
            }
        }
        return out;
    }

    @Test
    void everyModeIsBitIdenticalOnOneTwoAndFourThreadsAndStepIntoMatchesStep() {
        for (AutoReset mode : AutoReset.values()) {
            List<String> one = run(mode, 1, false);
            String all = String.join("\n", one);
            assertTrue(all.contains("true"), mode + ": some episodes ended");
            assertEquals(one, run(mode, 2, false), mode + " on 2 threads");
            assertEquals(one, run(mode, 4, false), mode + " on 4 threads");
            assertEquals(one, run(mode, 2, true), mode + ": stepInto writes what step returns");
            if (mode != AutoReset.SAME_STEP) {
                assertEquals(one, run(mode, 1, true, true), mode + ": stepInto through a wrapper, too");
            }
        }
    }

    @Test
    void aFactoryThatThrowsOrSpacesThatDifferCloseTheEnvironmentsAlreadyBuilt() {
        List<Environment> built = new ArrayList<>();
        IllegalStateException boom = assertThrows(IllegalStateException.class,
                () -> VectorEnvironment.of(3, 1, i -> {
                    if (i == 2) {
                        throw new IllegalStateException("no world for 2");
                    }
                    Environment e = exp02(10);
                    built.add(e);
                    return e;
                }));
        assertEquals("no world for 2", boom.getMessage());
        assertEquals(2, built.size());
        assertTrue(built.stream().allMatch(Environment::isClosed), "environments 0 and 1 are closed");

        List<Environment> differ = new ArrayList<>();
        assertThrows(IllegalArgumentException.class, () -> VectorEnvironment.of(2, 1, i -> {
            Environment e = i == 0 ? exp02(10) : LearningAgent.builder(
                    AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE), SimOutsideCommunication.of(STATIC))
                    .buildEnvironment(10);
            differ.add(e);
            return e;
        }));
        assertTrue(differ.stream().allMatch(Environment::isClosed), "the refused one too");
    }

    @Test
    void theBatchRefusesAnotherShape() {
        try (VectorEnvironment v = twoStanding(AutoReset.SAME_STEP)) {
            assertThrows(IllegalArgumentException.class, () -> v.resetInto(1, new VectorBatch(3, 5)));
            VectorBatch b = v.newBatch();
            v.resetInto(1, b);
            assertArrayEquals(v.observationSpace().flatten(exp02(2).reset(VectorEnvironment.seeds(1, 2)[0])
                    .observation()), b.observations()[0]);
        }
    }
}
