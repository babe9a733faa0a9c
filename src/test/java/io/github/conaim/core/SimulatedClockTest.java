package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class SimulatedClockTest {

    @Test
    void movesOnlyWhenTold() {
        SimulatedClock c = new SimulatedClock();
        assertEquals(0L, c.millis());
        c.advance(100);
        c.advance(0);
        assertEquals(100L, c.millis());
        c.set(250);
        assertEquals(250L, c.millis());
        c.set(250);
        assertEquals(250L, c.millis());
        assertEquals(7L, new SimulatedClock(7).millis());
    }

    @Test
    void neverGoesBackwardsExceptByReset() {
        SimulatedClock c = new SimulatedClock(500);
        IllegalArgumentException back = assertThrows(IllegalArgumentException.class, () -> c.set(499));
        assertTrue(back.getMessage().contains("499"), back.getMessage());
        assertThrows(IllegalArgumentException.class, () -> c.advance(-1));
        assertEquals(500L, c.millis());
        c.reset(0);
        assertEquals(0L, c.millis());
    }

    @Test
    void systemClockReadsWallTime() {
        long before = System.currentTimeMillis();
        long t = SystemClock.INSTANCE.millis();
        assertTrue(t >= before && t <= System.currentTimeMillis());
    }
}
