package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class WrappersTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");
    private static final AgentSpec EXP02 = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
    /** DO_NOTHING in EXP02's set: the robot stands, so no episode collides. */
    private static final int STAND = 2;

    private static Environment env(AgentSpec spec, int maxActions) {
        return LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(maxActions);
    }

    /** Every reward 0.5. */
    private static final class Half extends RewardWrapper {
        Half(Env env) {
            super(env);
        }

        @Override
        protected double reward(Environment.StepResult step) {
            return 0.5;
        }
    }

    @Test
    void timeLimitTruncatesTheStepThatReachesItAndReportsTheSmallerLimit() {
        TimeLimit t = new TimeLimit(env(EXP02, 700), 3);
        assertEquals(3, t.envSpec().maxEpisodeSteps());
        assertEquals(2, new TimeLimit(env(EXP02, 2), 3).envSpec().maxEpisodeSteps());
        t.reset(1L);
        assertFalse(t.step(STAND).done());
        assertFalse(t.step(STAND).done());
        Environment.StepResult third = t.step(STAND);
        assertTrue(third.truncated());
        assertFalse(third.terminated());
        assertEquals(3, t.elapsedSteps());
        t.reset();
        assertEquals(0, t.elapsedSteps(), "a reset starts the count again");
        assertFalse(t.step(STAND).done());
    }

    @Test
    void recordEpisodeStatisticsPutsReturnLengthAndSimulatedTimeInTheEndingStepsInfo() {
        RecordEpisodeStatistics s = new RecordEpisodeStatistics(new TimeLimit(new Half(env(EXP02, 700)), 4), 2);
        for (int episode = 0; episode < 3; episode++) {
            s.reset(episode);
            for (int k = 0; k < 3; k++) {
                assertFalse(s.step(STAND).info().extra().containsKey(RecordEpisodeStatistics.KEY));
            }
            Environment.StepResult end = s.step(STAND);
            assertTrue(end.truncated());
            // hand-worked: 4 steps of 0.5, 4 cycles of 100 ms
            assertEquals(new RecordEpisodeStatistics.Statistics(2.0, 4, 0.4),
                    end.info().extra().get(RecordEpisodeStatistics.KEY));
        }
        assertEquals(List.of(2.0, 2.0), s.returns(), "the last two are kept");
        assertEquals(List.of(4, 4), s.lengths());
    }

    @Test
    void theNoveltyBonusWrapperGivesTheRewardsOfTheSpecsNoveltyTerm() {
        AgentSpec base = EXP02.withRewards(AgentSpec.Rewards.THESIS);
        Environment inSpec = env(base.withRewards(base.rewards().withNovelty(2.0)), 120);
        NoveltyBonus wrapped = new NoveltyBonus(env(base, 120), 2.0);
        Environment plain = env(base, 120);
        SplittableRandom r = new SplittableRandom(3);
        int bonuses = 0;
        for (int episode = 0; episode < 3; episode++) {
            inSpec.reset(episode);
            wrapped.reset(episode);
            plain.reset(episode);
            Environment.StepResult a;
            do {
                int action = r.nextInt(2); // forward or rotate: the robot moves
                a = inSpec.step(action);
                Environment.StepResult b = wrapped.step(action);
                Environment.StepResult c = plain.step(action);
                assertEquals(a.reward(), b.reward(), 0.0);
                assertEquals(a.observation(), b.observation());
                bonuses += a.reward() != c.reward() ? 1 : 0;
            } while (!a.done());
        }
        assertTrue(bonuses > 3, "the bonus was earned " + bonuses + " times");
    }

    @Test
    void aWrapperThatChangesTheObservationSpaceDeclaresItAndAMismatchIsRefusedWhenBuilt() {
        Environment e = env(EXP02, 50);
        ObservationSpace inner = e.observationSpace();
        ObservationSpace narrower = new ObservationSpace(List.of(new Space.Box("sonar", List.of(8), 0.0, 0.25, "")));
        IllegalArgumentException bad = assertThrows(IllegalArgumentException.class,
                () -> new ObservationWrapper(e, narrower, o -> Environment.Observation.of(java.util.Map.of("sonar",
                        o.sonar()))));
        assertTrue(bad.getMessage().contains("sonar"), bad.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new ObservationWrapper(e, inner, o -> null));

        ObservationWrapper flat = ObservationWrapper.flatten(e);
        assertEquals(List.of("observation"), flat.observationSpace().names());
        Environment.Observation o = flat.reset(2L).observation();
        assertTrue(flat.observationSpace().contains(o), flat.observationSpace().violations(o).toString());
        assertEquals(inner.flat().size(), o.box("observation").length);
        assertEquals(flat.observationSpace().flat().size(), inner.flat().size());
    }

    @Test
    void anActionWrapperMapsItsDeclaredActionsAndRefusesOneOutsideTheWrappedSpace() {
        Environment e = env(EXP02, 50);
        ActionSpace two = new ActionSpace(new Space.Discrete("action", 0, 2, "forward or stand"),
                List.of("MOVE_FORWARD", "DO_NOTHING"));
        ActionWrapper w = new ActionWrapper(e, two, a -> a == 0 ? 0 : STAND);
        assertEquals(two, w.actionSpace());
        assertEquals(STAND, w.action(1));
        Environment twin = env(EXP02, 50);
        w.reset(4L);
        twin.reset(4L);
        assertEquals(twin.step(STAND), w.step(1));
        assertEquals(twin.step(0), w.step(0));
        assertThrows(IllegalArgumentException.class, () -> w.step(2));
        IllegalArgumentException bad = assertThrows(IllegalArgumentException.class,
                () -> new ActionWrapper(e, two, a -> a + 2));
        assertTrue(bad.getMessage().contains("maps to 3"), bad.getMessage());
    }

    @Test
    void wrappersComposeAndTheInnermostIsReachable() {
        Environment e = env(EXP02, 700);
        Env stack = ObservationWrapper.flatten(new RecordEpisodeStatistics(new TimeLimit(new NoveltyBonus(e, 1.0), 5)));
        assertSame(e, stack.unwrapped());
        assertEquals(5, stack.envSpec().maxEpisodeSteps());
        assertSame(e.random(), stack.random());
        stack.reset(9L);
        Environment.StepResult last = null;
        for (int k = 0; k < 5; k++) {
            last = stack.step(0);
            if (last.done()) {
                break;
            }
        }
        assertTrue(last.done());
        RecordEpisodeStatistics.Statistics s = (RecordEpisodeStatistics.Statistics) last.info().extra()
                .get(RecordEpisodeStatistics.KEY);
        assertEquals(last.info().actions(), s.l());
        assertTrue(stack.observationSpace().contains(last.observation()));
        stack.close();
        assertTrue(e.isClosed(), "closing the outermost closes the environment");
        assertThrows(IllegalArgumentException.class, () -> new TimeLimit(e, 3), "a closed environment is not wrapped");
        assertNotEquals(0, s.r());
    }
}
