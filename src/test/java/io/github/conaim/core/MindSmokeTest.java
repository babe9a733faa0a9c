package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class MindSmokeTest {

    /** A producer writes the cycle count, a consumer in a later phase doubles it. */
    @Test
    void steppedCycleRunsPhasesInOrderOnTheSimulatedClock() {
        Mind mind = Mind.stepped(100);
        MemoryObject count = mind.createMemoryObject("COUNT", 0);
        MemoryObject doubled = mind.createMemoryObject("DOUBLED", 0);
        Codelet consumer = new Codelet() {
            @Override public void accessMemoryObjects() { }
            @Override public void calculateActivation() { }
            @Override public void proc() { doubled.setI(2 * (Integer) count.getI()); }
        };
        Codelet producer = new Codelet() {
            @Override public void accessMemoryObjects() { }
            @Override public void calculateActivation() { }
            @Override public void proc() { count.setI((Integer) count.getI() + 1); }
        };
        mind.insertCodelet(consumer, CyclePhase.BEHAVIOR);
        mind.insertCodelet(producer, CyclePhase.PERCEPTION);
        for (int i = 0; i < 3; i++) {
            mind.step();
        }
        assertEquals(3, count.getI());
        assertEquals(6, doubled.getI());
        assertEquals(200L, doubled.getTimestamp());
        assertEquals(300L, mind.getClock().millis());
    }
}
