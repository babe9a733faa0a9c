package io.github.conaim.attention;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sensory.TimedMap;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Winner-takes-all and the bookkeeping of the active list (SPEC §5), with salience maps given by hand. */
class DecisionMakingCodeletTest {

    private static final Winner.Origin EXO = Winner.Origin.EXOGENOUS;

    private final Mind mind = Mind.stepped(100);
    private final MemoryObject salience = mind.createMemoryObject("L");
    private final MemoryObject attentional = mind.createMemoryObject("M");
    private final MemoryObject winners = mind.createMemoryObject("WINNERS");
    private final MemoryObject winner = mind.createMemoryObject("WINNER");
    private final DecisionMakingCodelet dm =
            new DecisionMakingCodelet(salience, attentional, winners, winner, new ExponentialInhibitionOfReturn(), 8);

    DecisionMakingCodeletTest() {
        mind.insertCodelet(dm, CyclePhase.ATTENTION);
    }

    /** Runs one cycle at {@code t} on a salience map whose argmax is {@code peak} (or all {@code base}). */
    private void cycle(long t, int peak) {
        double[] l = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
        if (peak >= 0) {
            l[peak] = 0.9;
        }
        salience.setI(new TimedMap(l, t));
        mind.stepAt(t);
    }

    @SuppressWarnings("unchecked")
    private List<Winner> winners() {
        return (List<Winner>) winners.getI();
    }

    @Test
    void noWinnerWhenTheMaximumIsNotPositive() {
        salience.setI(new TimedMap(new double[8], 0));
        mind.stepAt(0);
        assertEquals(-1, winner.getI());
        assertEquals(List.of(), winners());
        salience.setI(new TimedMap(new double[] {-1, -0.5, -2, -3, -1, -1, -1, -1}, 100));
        mind.stepAt(100);
        assertEquals(-1, winner.getI());
        assertEquals(0, dm.getRecordedCount());
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, ((TimedMap) attentional.getI()).toArray(), 0.0);
    }

    @Test
    void aWinnerIsRecordedOnlyWhenTheArgmaxChanges() {
        cycle(0, 2);
        cycle(100, 2);
        cycle(200, 2);
        assertEquals(List.of(new Winner(2, 0, EXO)), winners());
        cycle(300, 5);
        cycle(400, 5);
        cycle(500, 2); // differs from the last recorded (5), so 2 is recorded again
        assertEquals(List.of(new Winner(2, 0, EXO), new Winner(5, 300, EXO), new Winner(2, 500, EXO)), winners());
        assertEquals(3, dm.getRecordedCount());
        assertEquals(2, winner.getI());
        cycle(600, -1); // a flat positive map: argmax 0 by the lowest-index rule
        assertEquals(0, winner.getI());
        assertEquals(new Winner(0, 600, EXO), winners().get(3));
    }

    @Test
    void tiesGoToTheLowestIndex() {
        salience.setI(new TimedMap(new double[] {0.1, 0.7, 0.2, 0.7, 0.7, 0, 0, 0}, 0));
        mind.stepAt(0);
        assertEquals(1, winner.getI());
        assertEquals(List.of(new Winner(1, 0, EXO)), winners());
    }

    @Test
    void theSameIndexIsRecordedAgainOnceItsCourseIsOverAndHasLeftTheList() {
        cycle(0, 4);
        cycle(8000, 4); // Δ = 8000: still in its course, in the list, the same index: not recorded
        assertEquals(List.of(new Winner(4, 0, EXO)), winners());
        cycle(8100, 4); // chosen against the list as cycle 8000 left it: not recorded; then Δ = 8100 > 8000: leaves
        assertEquals(List.of(), winners());
        cycle(8200, 4); // empty list: any positive argmax is recorded
        assertEquals(List.of(new Winner(4, 8200, EXO)), winners());
        assertEquals(2, dm.getRecordedCount());
    }

    @Test
    void theAttentionalMapIsComputedAtTheCycleTimeAfterTheWinnerIsAdded() {
        cycle(0, 6);
        // the new winner has Δ = 0: M(0) is all ones and stamped 0
        TimedMap m0 = (TimedMap) attentional.getI();
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, m0.toArray(), 0.0);
        assertEquals(0L, m0.getTimestamp());
        cycle(2256, 6);
        double k = Math.exp(-0.256) - Math.exp(-2.56);
        TimedMap m = (TimedMap) attentional.getI();
        assertEquals(1 + k, m.get(6), 1e-12);
        assertEquals(1 + k * Math.exp(-2), m.get(7), 1e-12);
        assertEquals(2256L, m.getTimestamp());
    }

    @Test
    void aCustomCourseAndResetArePluggedIn() {
        InhibitionOfReturn flat = new InhibitionOfReturn() {
            @Override
            public boolean isOver(Winner w, long now) {
                return now - w.firingTime() > 500;
            }

            @Override
            public void contribute(Winner w, long now, double[] map) {
                map[w.index()] -= 0.25;
            }
        };
        MemoryObject m = mind.createMemoryObject("M2");
        MemoryObject ws = mind.createMemoryObject("W2");
        DecisionMakingCodelet custom = new DecisionMakingCodelet(salience, m, ws, mind.createMemoryObject("X2"), flat, 8);
        mind.insertCodelet(custom, CyclePhase.ATTENTION);
        cycle(0, 1);
        assertArrayEquals(new double[] {1, 0.75, 1, 1, 1, 1, 1, 1}, ((TimedMap) m.getI()).toArray(), 0.0);
        cycle(600, 3); // winner 1 is over (Δ = 600 > 500); winner 3 is new
        assertEquals(List.of(new Winner(3, 600, EXO)), ws.getI());
        custom.reset();
        assertEquals(List.of(), ws.getI());
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, ((TimedMap) m.getI()).toArray(), 0.0);
        assertEquals(0, custom.getRecordedCount());
    }

    @Test
    void winnersAreValidated() {
        assertThrows(IllegalArgumentException.class, () -> new Winner(-1, 0, EXO));
    }
}
