package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The learner codelet under CST semantics, in a stepped mind with a scripted perception. Unless a
 * test says otherwise: prefilled table, ACTION_ORDER ties, e = 1 (always greedy, one draw per
 * choice), Q(0, forward) = 1, Q(1, left) = 2, Q(2, nothing) = 3, every other pair recorded at 0;
 * α = 0.5, γ = 0.9; rewards forward 1, turn 0.5, nothing 0, collision −1.
 */
class LearnerCodeletCstTest {

    private static final int FORWARD = 0;
    private static final int LEFT = 1;
    private static final int RIGHT = 2;
    private static final int NOTHING = 3;
    private static final double EPS = 1e-12;

    private Mind mind;
    private MemoryObject state;
    private MemoryObject action;
    private CstQLearning q;
    private LearnerCodelet learner;
    private final List<String> events = new ArrayList<>();
    private final Script script = new Script();

    private final class Script extends Codelet {
        int next;
        int[] states = new int[0];

        @Override public void accessMemoryObjects() { }
        @Override public void calculateActivation() { }
        @Override public void proc() {
            state.setI(states[next++]);
        }
    }

    private void wire(CstOptions.RewardAlignment alignment) {
        CstOptions o = CstOptions.DEFAULTS.withPrefill(true).withTieOrder(CstOptions.TieOrder.ACTION_ORDER)
                .withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON).withRewardAlignment(alignment);
        q = (CstQLearning) TabularLearner.create(LearnerSemantics.CST, o, 3, ActionSet.NON_ATTENTIVE, 5L);
        q.setE(1.0);
        q.setQ(1.0, 0, FORWARD);
        q.setQ(2.0, 1, LEFT);
        q.setQ(3.0, 2, NOTHING);
        wire(q);
    }

    private void wire(CstQLearning learnerTable) {
        mind = Mind.stepped(100);
        state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        learner = new LearnerCodelet(learnerTable, ActionSet.NON_ATTENTIVE, ActionRewards.withCollision(-1.0));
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

    @Test
    void codeletExposesTheCstLearner() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        assertEquals(LearnerSemantics.CST, learner.getSemantics());
        assertSame(q, learner.getLearner());
        assertThrows(IllegalStateException.class, learner::getQLearning);
    }

    /**
     * ALIGNED: s = 0 → forward (nothing pending); s = 1 → left, r = reward(forward) = 1,
     * Q(0,F) = 1 + 0.5 (1 + 0.9·2 − 1) = 1.9.
     */
    @Test
    void alignedCreditsThePreviousActionsReward() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        states(0, 1, 2);
        learner.beginEpisode(0);
        mind.step();
        assertEquals(Action.MOVE_FORWARD, action.getI());
        assertEquals(1.0, q.getQ(0, FORWARD));
        assertEquals(0.0, learner.getEpisodeReward());
        assertTrue(Double.isNaN(learner.getLastReward()));
        mind.step();
        assertEquals(Action.TURN_LEFT, action.getI());
        assertEquals(1.9, q.getQ(0, FORWARD), EPS);
        assertEquals(1.0, learner.getEpisodeReward());
        assertEquals(1, q.getPendingState());
        assertEquals(LEFT, q.getPendingAction());
    }

    /**
     * SHIFTED: the reward passed with (s_1, a_1 = left) is reward(left) = 0.5 and goes to (0, F):
     * Q(0,F) = 1 + 0.5 (0.5 + 1.8 − 1) = 1.65. reward(forward) of the first cycle reached no pair
     * and is not counted.
     */
    @Test
    void shiftedCreditsTheNewActionsRewardToThePreviousPair() {
        wire(CstOptions.RewardAlignment.SHIFTED);
        states(0, 1, 2);
        learner.beginEpisode(0);
        mind.step();
        assertEquals(0.0, learner.getEpisodeReward());
        mind.step();
        assertEquals(1.65, q.getQ(0, FORWARD), EPS);
        assertEquals(0.5, learner.getEpisodeReward());
        assertEquals(0.5, learner.getLastReward());
    }

    /**
     * A collision arms a final cycle: it reads the post-collision state 2 and updates (1, L) with
     * the collision reward, bootstrapping: Q(1,L) = 2 + 0.5 (−1 + 0.9·3 − 2) = 1.85.
     */
    @Test
    void collisionIsCreditedInAFinalCycleThatBootstraps() {
        for (CstOptions.RewardAlignment al : CstOptions.RewardAlignment.values()) {
            events.clear();
            wire(al);
            states(0, 1, 2);
            learner.beginEpisode(0);
            mind.step();
            mind.step();
            Long written = action.getTimestamp();
            learner.endEpisodeTerminal();
            assertTrue(learner.isFinalCycleDue());
            assertTrue(learner.isEpisodeOpen());
            assertEquals(2.0, q.getQ(1, LEFT)); // not yet
            IllegalStateException e = assertThrows(IllegalStateException.class, () -> learner.beginEpisode(1));
            assertTrue(e.getMessage().contains("collision"), e.getMessage());
            assertThrows(IllegalStateException.class, () -> learner.endEpisodeTruncated());
            mind.step();
            assertEquals(1.85, q.getQ(1, LEFT), EPS, al.name());
            assertEquals(written, action.getTimestamp(), "the final cycle writes no action");
            assertFalse(learner.isEpisodeOpen());
            assertFalse(learner.isFinalCycleDue());
            assertEquals(2, learner.getEpisodeSteps());
            assertEquals(-1.0, learner.getLastReward());
            // ALIGNED: 1 (forward) − 1 (collision); SHIFTED: 0.5 (left, credited to forward's pair) − 1
            assertEquals(al == CstOptions.RewardAlignment.ALIGNED ? 0.0 : -0.5, learner.getEpisodeReward(), EPS);
            assertEquals(List.of("start 0", "end 0 terminal"), events);
            assertEquals(-1, q.getPendingState());
            assertEquals(LEFT, q.getStickyAction());
        }
    }

    /** ALIGNED truncation: Q(1,L) = 2 + 0.5 (0.5 + 0.9·3 − 2) = 2.6; SHIFTED drops the pair. */
    @Test
    void truncationCreditsTheLastActionWhenAlignedAndNothingWhenShifted() {
        for (CstOptions.RewardAlignment al : CstOptions.RewardAlignment.values()) {
            events.clear();
            wire(al);
            states(0, 1, 2);
            learner.beginEpisode(0);
            mind.step();
            mind.step();
            learner.endEpisodeTruncated();
            assertTrue(learner.isFinalCycleDue());
            mind.step();
            boolean aligned = al == CstOptions.RewardAlignment.ALIGNED;
            assertEquals(aligned ? 2.6 : 2.0, q.getQ(1, LEFT), EPS, al.name());
            assertEquals(aligned ? 1.5 : 0.5, learner.getEpisodeReward(), EPS);
            assertEquals(List.of("start 0", "end 0 truncated"), events);
            assertEquals(-1, q.getPendingState());
        }
    }

    @Test
    void anEpisodeWithNoActionClosesAtOnce() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        learner.beginEpisode(0);
        learner.endEpisodeTerminal();
        assertFalse(learner.isFinalCycleDue());
        assertFalse(learner.isEpisodeOpen());
    }

    /** The next episode's first cycle updates nothing: the pending pair went with the episode. */
    @Test
    void pendingPairIsClearedAtEpisodeEnd() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        states(0, 1, 2, 0);
        learner.beginEpisode(0);
        mind.step();
        mind.step();
        learner.endEpisodeTerminal();
        mind.step();
        double[] row1 = q.getActionValues(1);
        double[] row2 = q.getActionValues(2);
        learner.beginEpisode(1);
        mind.step(); // s = 0
        org.junit.jupiter.api.Assertions.assertArrayEquals(row1, q.getActionValues(1));
        org.junit.jupiter.api.Assertions.assertArrayEquals(row2, q.getActionValues(2));
        assertEquals(0.0, learner.getEpisodeReward());
        assertEquals(0, q.getPendingState());
    }

    /**
     * e = 0 (ε = 1 by default meaning): random choices, scripted. The first draws right; the next
     * cycle repeats it (v &lt; b); after the episode the sticky action carries over.
     */
    @Test
    void stickyActionPersistsAcrossEpisodes() {
        ScriptedRandom r = new ScriptedRandom(0.5, 0.99, RIGHT, 0.5, 0.10);
        CstQLearning c = new CstQLearning(3, 4, r, CstOptions.DEFAULTS, ActionSet.NON_ATTENTIVE.asList().stream()
                .map(Action::name).toList());
        c.setEpsilon(1.0);
        assertEquals(0.0, c.getE());
        wire(c);
        states(0, 1, 2, 1);
        learner.beginEpisode(0);
        mind.step();
        assertEquals(Action.TURN_RIGHT, action.getI());
        mind.step();
        assertEquals(Action.TURN_RIGHT, action.getI());
        learner.endEpisodeTruncated();
        mind.step();
        assertEquals(0, r.remaining());
        learner.beginEpisode(1);
        r.add(0.5, 0.3);
        mind.step();
        assertEquals(Action.TURN_RIGHT, action.getI());
        assertEquals(0, r.remaining());
    }

    @Test
    void frozenLearningLeavesTheTableButTracksAndCounts() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        learner.setLearning(false);
        states(0, 1, 2);
        learner.beginEpisode(0);
        mind.step();
        mind.step();
        learner.endEpisodeTerminal();
        mind.step();
        assertEquals(1.0, q.getQ(0, FORWARD));
        assertEquals(2.0, q.getQ(1, LEFT));
        assertEquals(0.0, learner.getEpisodeReward()); // 1 − 1
        assertEquals(LEFT, q.getStickyAction());
        assertEquals(-1, q.getPendingState());
    }

    @Test
    void trainingScheduleIsMappedByTheEMeaning() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        learner.setTrainingSchedule(LinearEpsilonSchedule.thesis(11));
        learner.beginEpisode(5);
        assertEquals(0.475, q.getE(), 1e-15); // GREEDY_IS_EPSILON in this fixture: e = v
        assertEquals(0.525, q.getEpsilon(), 1e-15);
    }

    /** A schedule set as a test's ε is the probability of a random action, whatever the e meaning. */
    @Test
    void testScheduleIsTheProbabilityOfARandomAction() {
        wire(CstOptions.RewardAlignment.ALIGNED);
        learner.setEpsilonSchedule(EpsilonSchedule.constant(0.05));
        learner.beginEpisode(0);
        assertEquals(0.95, q.getE(), 1e-15);
        assertEquals(0.05, q.getEpsilon(), 1e-15);
    }

    /** STANDARD keeps its immediate terminal update: no final cycle after a collision. */
    @Test
    void standardCollisionNeedsNoFinalCycle() {
        mind = Mind.stepped(100);
        state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        QLearning std = new QLearning(3, 4, 1L);
        learner = new LearnerCodelet(std, ActionSet.NON_ATTENTIVE, ActionRewards.thesis());
        learner.addInput(state);
        learner.addOutput(action);
        mind.insertCodelet(learner, CyclePhase.LEARNING);
        mind.insertCodelet(script, CyclePhase.PERCEPTION);
        states(0);
        learner.beginEpisode(0);
        mind.step();
        learner.endEpisodeTerminal();
        assertFalse(learner.isFinalCycleDue());
        assertFalse(learner.isEpisodeOpen());
        assertEquals(LearnerSemantics.STANDARD, learner.getSemantics());
        assertSame(std, learner.getQLearning());
    }
}
