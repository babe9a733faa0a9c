package io.github.conaim.behavior;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.behavior.ReflexExplorer.Move;
import org.junit.jupiter.api.Test;

class ReflexExplorerTest {

    private static final double[] CLEAR = {1, 1, 1, 1, 1, 1, 1, 1};

    @Test
    void drivesForwardWhenClearAndTurnsTowardsTheClearerSideWithHysteresis() {
        ReflexExplorer.Driver d = ReflexExplorer.FROZEN.driver();
        assertEquals(Move.FORWARD, d.decide(CLEAR));
        // a wall 0.3 m ahead (below 0.4), the right side clearer than the left: turn right
        assertEquals(Move.RIGHT, d.decide(new double[] {0.5, 0.5, 0.3, 0.3, 0.3, 0.3, 0.9, 0.9}));
        // still turning while the front is below 0.6, even with the left now clearer
        assertEquals(Move.RIGHT, d.decide(new double[] {1, 1, 0.55, 0.5, 0.5, 0.5, 0.2, 0.2}));
        // the front reaches 0.6: the turn ends, and with both sides clear it drives on
        assertEquals(Move.FORWARD, d.decide(new double[] {1, 1, 0.6, 0.6, 0.6, 0.6, 1, 1}));
        // a tie between the sides turns left
        assertEquals(Move.LEFT, d.decide(new double[] {1, 1, 0.39, 1, 1, 1, 1, 1}));
        d.reset();
        assertEquals(Move.FORWARD, d.decide(new double[] {1, 1, 0.45, 1, 1, 1, 1, 1}), "0.45 m ahead is not below 0.4");
    }

    @Test
    void steersAwayFromANearSideForOneCycleOnly() {
        ReflexExplorer.Driver d = ReflexExplorer.FROZEN.driver();
        assertEquals(Move.RIGHT, d.decide(new double[] {0.15, 1, 1, 1, 1, 1, 1, 1}));
        assertEquals(Move.FORWARD, d.decide(CLEAR), "a side steer holds no turn");
        assertEquals(Move.LEFT, d.decide(new double[] {1, 1, 1, 1, 1, 1, 0.9, 0.19}));
        assertEquals(Move.RIGHT, d.decide(new double[] {0.1, 1, 1, 1, 1, 1, 0.9, 0.15}), "the nearer side wins");
    }

    @Test
    void wheelsOfEachMove() {
        WheelCommand fwd = new WheelCommand(4, 2);
        assertEquals(fwd, ReflexExplorer.Driver.wheels(Move.FORWARD, fwd));
        assertEquals(new WheelCommand(-3, 3), ReflexExplorer.Driver.wheels(Move.LEFT, fwd));
        assertEquals(new WheelCommand(3, -3), ReflexExplorer.Driver.wheels(Move.RIGHT, fwd));
        assertEquals(WheelCommand.STOP, ReflexExplorer.Driver.wheels(Move.STOP, fwd));
    }

    @Test
    void refusesBadReadingsAndDistances() {
        ReflexExplorer.Driver d = ReflexExplorer.FROZEN.driver();
        assertEquals("the reflex explorer reads 8 front sonars, got 7",
                assertThrows(IllegalArgumentException.class, () -> d.decide(new double[7])).getMessage());
        assertEquals("sonar reading 3 is NaN", assertThrows(IllegalArgumentException.class,
                () -> d.decide(new double[] {1, 1, 1, Double.NaN, 1, 1, 1, 1})).getMessage());
        assertEquals("clearDistance must be in [turnDistance, 10] m, got 0.3",
                assertThrows(IllegalArgumentException.class, () -> new ReflexExplorer(0.4, 0.3, 0.2)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new ReflexExplorer(0, 0.3, 0.2));
        assertThrows(IllegalArgumentException.class, () -> new ReflexExplorer(0.4, 0.6, Double.NaN));
    }
}
