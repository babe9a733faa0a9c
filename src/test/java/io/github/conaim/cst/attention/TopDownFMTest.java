package io.github.conaim.cst.attention;

import static io.github.conaim.cst.attention.CstTesting.floats;
import static io.github.conaim.cst.attention.CstTesting.stepFails;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import org.junit.jupiter.api.Test;

/** CST's top-down rule, hand-computed from its source, on a stepped mind. */
class TopDownFMTest {

    private static final class Rig {
        final Mind mind = Mind.stepped(100);
        final MemoryObject source = mind.createMemoryObject("SOURCE");
        final MemoryObject fm = mind.createMemoryObject("FM");
        final TopDownFM codelet;

        Rig(int mapDim, double[] goal, float saturation, int resolution, int ratio, int qdn) {
            codelet = new TopDownFM(0, "FM", 10, mapDim, floats(goal), saturation, resolution, ratio, qdn, false);
            codelet.addInput(source);
            codelet.addOutput(fm);
            mind.insertCodelet(codelet);
        }

        Object run(Object image) {
            source.setI(image);
            mind.step();
            return fm.getI();
        }
    }

    @Test
    void eachRegionScoresItsDistanceToTheGoalInBandsOfAFifth() {
        // 2x2 image, one pixel per region, goal 100, saturation 100: distances 0, 0.3, 0.55 and,
        // the last pixel never being read (CST's scan stops one pixel short), |0 − 100|/100 = 1
        Rig r = new Rig(4, new double[] {100}, 100, 2, 2, 1);
        assertEquals(floats(1, 0.75, 0.5, 0), r.run(floats(100, 70, 45, 100)));
        assertEquals(1, r.codelet.steps);
    }

    @Test
    void theFarthestChannelDecidesTheBand() {
        // one region of 4 pixels, 2 channels, goal (0, 0), saturation 100; pixels (10, 50) × 3
        // and the unread last one (0, 0): means 7.5 and 37.5, distances 0.075 and 0.375 → 0.75
        Rig r = new Rig(1, new double[] {0, 0}, 100, 2, 1, 2);
        assertEquals(floats(0.75), r.run(floats(10, 50, 10, 50, 10, 50, 10, 50)));
        // distance 0.7 on one channel → 0.25
        Rig far = new Rig(1, new double[] {0, 0}, 100, 2, 1, 2);
        assertEquals(floats(0.25), far.run(floats(0, 280.0 / 3, 0, 280.0 / 3, 0, 280.0 / 3, 0, 0)));
    }

    @Test
    void aPixelTheInputDoesNotReachKeepsItsValueOfThePreviousRun() {
        Rig r = new Rig(4, new double[] {100}, 100, 2, 2, 1);
        r.run(floats(100, 70, 45, 100));
        // a two-pixel input updates pixel 0 only: 70 and 45 stay
        assertEquals(floats(0.75, 0.75, 0.5, 0), r.run(floats(70, 0)));
    }

    @Test
    void theGoalCanBeChangedBetweenRuns() {
        Rig r = new Rig(4, new double[] {100}, 100, 2, 2, 1);
        r.run(floats(100, 70, 45, 100));
        r.codelet.setGoal(floats(45));
        // distances 0.55, 0.25, 0 and (the unread last pixel) 0.45
        assertEquals(floats(0.5, 0.75, 1, 0.5), r.run(floats(100, 70, 45, 100)));
        assertEquals(floats(45), r.codelet.getGoal());
    }

    @Test
    void aGoalOfAnotherLengthThanTheChannelsIsRejectedNamingBoth() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new TopDownFM(0, "FM", 10, 16, floats(255, 0), 255, 16, 4, 3, false));
        assertTrue(e.getMessage().contains("the goal has 2 values, one per channel is needed (qdn = 3)"), e.getMessage());
        Rig r = new Rig(4, new double[] {100}, 100, 2, 2, 1);
        e = assertThrows(IllegalArgumentException.class, () -> r.codelet.setGoal(floats(1, 2)));
        assertTrue(e.getMessage().contains("the goal has 2 values"), e.getMessage());
    }

    @Test
    void anInputLongerThanTheImageNamesTheMemory() {
        Rig r = new Rig(4, new double[] {100}, 100, 2, 2, 1);
        r.source.setI(floats(1, 2, 3, 4, 5, 6));
        String m = stepFails(r.mind);
        assertTrue(m.contains("input memory 'SOURCE' holds 6 values, more than resolution² × qdn = 4"), m);
    }

    @Test
    void theWinnersInputIsBound() {
        Rig r = new Rig(4, new double[] {100}, 100, 2, 2, 1);
        MemoryObject winners = r.mind.createMemoryObject("WINNERS");
        r.codelet.addInput(winners);
        r.run(floats(100, 70, 45, 100));
        assertSame(winners, r.codelet.winners);
    }
}
