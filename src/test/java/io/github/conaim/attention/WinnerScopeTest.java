package io.github.conaim.attention;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sensory.TimedMap;
import org.junit.jupiter.api.Test;

/** The winner-takes-all over the last maps ({@link WinnerScope#BUFFER}), with maps given by hand. */
class WinnerScopeTest {

    private final Mind mind = Mind.stepped(100);
    private final MemoryObject salience = mind.createMemoryObject("L");
    private final MemoryObject attentional = mind.createMemoryObject("M");
    private final MemoryObject winners = mind.createMemoryObject("WINNERS");
    private final MemoryObject winner = mind.createMemoryObject("WINNER");
    private final DecisionMakingCodelet dm = new DecisionMakingCodelet(salience, attentional, winners, winner,
            new NoInhibitionOfReturn(8000), 4);

    WinnerScopeTest() {
        mind.insertCodelet(dm, CyclePhase.ATTENTION);
    }

    private int cycle(long t, double... l) {
        salience.setI(new TimedMap(l, t));
        mind.stepAt(t);
        return (Integer) winner.getI();
    }

    @Test
    void aStrongValueKeepsWinningForTheLengthOfTheWindow() {
        dm.setWinnerScope(WinnerScope.BUFFER, 3);
        assertEquals(WinnerScope.BUFFER, dm.getWinnerScope());
        assertEquals(2, cycle(0, 0.1, 0.2, 0.9, 0.1));
        assertEquals(2, cycle(100, 0.5, 0.1, 0.1, 0.1)); // the current argmax is 0; 0.9 is still in the window
        assertEquals(2, cycle(200, 0.1, 0.1, 0.1, 0.6)); // window: t = 0, 100, 200
        assertEquals(3, cycle(300, 0.1, 0.1, 0.1, 0.2)); // t = 0 left: 0.6 at index 3 (t = 200) is the greatest
        assertEquals(3, cycle(400, 0.3, 0.1, 0.1, 0.1));
        assertEquals(0, cycle(500, 0.3, 0.1, 0.1, 0.1)); // t = 200 left: 0.3 at index 0 (t = 400 first) wins
    }

    @Test
    void equalMaximaGoToTheOldestMapThenTheLowestIndex() {
        dm.setWinnerScope(WinnerScope.BUFFER, 5);
        assertEquals(3, cycle(0, 0.1, 0.1, 0.1, 0.8));
        assertEquals(3, cycle(100, 0.8, 0.1, 0.1, 0.1)); // ties with the older 0.8 at index 3
        assertEquals(1, cycle(200, 0.1, 0.9, 0.1, 0.1)); // a greater value takes over at once
    }

    @Test
    void noWinnerWhileNothingInTheWindowIsPositiveAndAResetEmptiesIt() {
        dm.setWinnerScope(WinnerScope.BUFFER, 3);
        assertEquals(-1, cycle(0, 0, -1, 0, 0));
        assertEquals(1, cycle(100, 0, 0.4, 0, 0));
        dm.reset();
        assertEquals(-1, cycle(200, 0, 0, 0, 0)); // the 0.4 is forgotten
    }

    @Test
    void theCurrentMapScopeIsTheArgmaxOfTheCurrentMap() {
        assertEquals(WinnerScope.CURRENT_MAP, dm.getWinnerScope());
        assertEquals(2, cycle(0, 0.1, 0.2, 0.9, 0.1));
        assertEquals(0, cycle(100, 0.5, 0.1, 0.1, 0.1));
        assertThrows(IllegalArgumentException.class, () -> dm.setWinnerScope(WinnerScope.BUFFER, 0));
    }
}
