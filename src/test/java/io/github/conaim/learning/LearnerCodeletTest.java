package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The learner in a stepped mind, with a scripted perception writing the state. Q is preset so that
 * greedy choices are unique: Q(0, forward) = 1, Q(1, turn left) = 2; α = 0.5, γ = 0.9, ε = 0.
 */
class LearnerCodeletTest {

    private static final int FORWARD = 0;
    private static final int LEFT = 1;

    private Mind mind;
    private MemoryObject state;
    private MemoryObject action;
    private QLearning q;
    private LearnerCodelet learner;
    private final List<String> events = new ArrayList<>();

    /** Writes the next scripted state in the PERCEPTION phase. */
    private final class Script extends Codelet {
        int next;
        int[] states = new int[0];

        @Override public void accessMemoryObjects() { }
        @Override public void calculateActivation() { }
        @Override public void proc() {
            state.setI(states[next++]);
        }
    }

    private final Script script = new Script();

    @BeforeEach
    void wire() {
        mind = Mind.stepped(100);
        state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        q = new QLearning(2, 4, 3L);
        q.setEpsilon(0.0);
        q.setQ(1.0, 0, FORWARD);
        q.setQ(2.0, 1, LEFT);
        learner = new LearnerCodelet(q, ActionSet.NON_ATTENTIVE, ActionRewards.thesis());
        learner.addInput(state);
        learner.addOutput(action);
        learner.addEpisodeListener(new EpisodeListener() {
            @Override public void episodeStarted(int episode) {
                events.add("start " + episode);
            }
            @Override public void episodeEnded(int episode, boolean terminal) {
                events.add("end " + episode + (terminal ? " terminal" : " truncated"));
            }
        });
        mind.insertCodelet(learner, CyclePhase.LEARNING);
        mind.insertCodelet(script, CyclePhase.PERCEPTION);
    }

    private void states(int... s) {
        script.states = s;
        script.next = 0;
    }

    /** s=0 → forward; s=1: r = 1, Q(0,F) = 1 + 0.5(1 + 0.9·2 − 1) = 1.9 → left. */
    private void twoCycles() {
        states(0, 1, 0);
        learner.beginEpisode(0);
        mind.step();
        assertEquals(Action.MOVE_FORWARD, action.getI());
        assertEquals(1.0, q.getQ(0, FORWARD)); // nothing to update in the first cycle
        mind.step();
        assertEquals(1.9, q.getQ(0, FORWARD), 1e-12);
        assertEquals(Action.TURN_LEFT, action.getI());
        assertEquals(1.0, learner.getLastReward());
    }

    /** Collision after the turn: the target is the collision reward 0: Q(1,L) = 2 + 0.5(0 − 2) = 1. */
    @Test
    void terminalStepTargetsTheCollisionReward() {
        twoCycles();
        learner.endEpisodeTerminal();
        assertEquals(1.0, q.getQ(1, LEFT), 1e-12);
        assertFalse(learner.isEpisodeOpen());
        assertEquals(2, learner.getEpisodeSteps());
        assertEquals(1.0, learner.getEpisodeReward(), 1e-12); // 1 (forward) + 0 (collision)
        assertArrayEquals(new int[] {1, 1, 0, 0}, learner.getActionCounts());
        assertEquals(List.of("start 0", "end 0 terminal"), events);
    }

    /**
     * Truncation: the final cycle reads s = 0 and bootstraps: r = 0.5 (turn),
     * Q(1,L) = 2 + 0.5(0.5 + 0.9·1.9 − 2) = 2.105; no new action is chosen.
     */
    @Test
    void truncatedStepBootstrapsInAFinalCycleThatChoosesNothing() {
        twoCycles();
        Long written = action.getTimestamp();
        learner.endEpisodeTruncated();
        assertTrue(learner.isEpisodeOpen());
        assertTrue(learner.isFinalCycleDue());
        assertEquals(2.0, q.getQ(1, LEFT)); // not yet: the next state is unknown
        assertThrows(IllegalStateException.class, () -> learner.beginEpisode(1));
        assertThrows(IllegalStateException.class, () -> learner.endEpisodeTerminal());
        mind.step();
        assertEquals(2.105, q.getQ(1, LEFT), 1e-12);
        assertEquals(written, action.getTimestamp(), "the final cycle writes no action");
        assertFalse(learner.isEpisodeOpen());
        assertEquals(2, learner.getEpisodeSteps());
        assertEquals(1.5, learner.getEpisodeReward(), 1e-12);
        assertEquals(List.of("start 0", "end 0 truncated"), events);
        learner.beginEpisode(1); // now allowed
    }

    @Test
    void anEpisodeWithAnActionNotYetRewardedCannotBeRestarted() {
        states(0);
        learner.beginEpisode(0);
        mind.step();
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> learner.beginEpisode(1));
        assertTrue(e.getMessage().contains("still open"), e.getMessage());
    }

    @Test
    void endingWithNoOpenEpisodeIsAnError() {
        assertThrows(IllegalStateException.class, () -> learner.endEpisodeTerminal());
        assertThrows(IllegalStateException.class, () -> learner.endEpisodeTruncated());
    }

    @Test
    void frozenLearnerChoosesAndCountsRewardsButDoesNotLearn() {
        learner.setLearning(false);
        twoCyclesFrozen();
        learner.endEpisodeTerminal();
        assertEquals(1.0, q.getQ(0, FORWARD));
        assertEquals(2.0, q.getQ(1, LEFT));
        assertEquals(1.0, learner.getEpisodeReward());
    }

    private void twoCyclesFrozen() {
        states(0, 1);
        learner.beginEpisode(0);
        mind.step();
        mind.step();
        assertEquals(Action.TURN_LEFT, action.getI());
    }

    @Test
    void scheduleSetsEpsilonAtEachEpisode() {
        learner.setEpsilonSchedule(LinearEpsilonSchedule.thesis(11));
        learner.beginEpisode(5);
        assertEquals(0.475, q.getEpsilon(), 1e-15);
        learner.beginEpisode(10); // no action yet: restarting is allowed
        assertEquals(0.0, q.getEpsilon());
    }

    @Test
    void aCycleWithNoOpenEpisodeOpensTheNext() {
        states(0, 1, 0);
        mind.step();
        assertTrue(learner.isEpisodeOpen());
        assertEquals(0, learner.getEpisode());
        mind.step();
        learner.endEpisodeTerminal();
        mind.step();
        assertEquals(1, learner.getEpisode());
        assertEquals(List.of("start 0", "end 0 terminal", "start 1"), events);
    }

    @Test
    void badStateMemoryFailsTheCycleNamingTheMemory() {
        learner.beginEpisode(0);
        states(7);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, () -> mind.step());
        assertEquals("Learner", e.getCodeletName());
        assertTrue(e.getCause().getMessage().contains("state 7 in memory 'STATE'"), e.getCause().getMessage());
    }

    @Test
    void missingMemoriesAreNamed() {
        Mind m = Mind.stepped(100);
        LearnerCodelet l = new LearnerCodelet(new QLearning(2, 3, 1), ActionSet.KEEP_AWAY, ActionRewards.thesis());
        m.insertCodelet(l, CyclePhase.LEARNING);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, m::step);
        assertInstanceOf(IllegalStateException.class, e.getCause());
        assertTrue(e.getCause().getMessage().contains("'STATE'"));
    }

    @Test
    void tableAndActionSetMustAgree() {
        assertThrows(IllegalArgumentException.class,
                () -> new LearnerCodelet(new QLearning(2, 3, 1), ActionSet.NON_ATTENTIVE, ActionRewards.thesis()));
    }

    @Test
    void aPluggedRewardFunctionIsUsed() {
        Mind m = Mind.stepped(100);
        MemoryObject s = m.createMemoryObject(LearnerCodelet.STATE_MEMORY, 0);
        MemoryObject a = m.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        QLearning table = new QLearning(1, 3, 1);
        table.setEpsilon(0);
        table.setQ(1.0, 0, 2); // do nothing is greedy
        LearnerCodelet l = new LearnerCodelet(table, ActionSet.GO_TO_SALIENCE, RewardFunction.ofAction((act, collided) -> act == Action.DO_NOTHING ? -1 : 5));
        l.addInput(s);
        l.addOutput(a);
        m.insertCodelet(l, CyclePhase.LEARNING);
        m.step();
        m.step(); // Q(0, nothing) = 1 + 0.5(−1 + 0.9·1 − 1) = 0.45
        assertEquals(0.45, table.getQ(0, 2), 1e-12);
        assertEquals(-1.0, l.getLastReward());
    }
}
