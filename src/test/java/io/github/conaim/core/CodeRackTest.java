package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class CodeRackTest {

    @Test
    void insertIsIdempotentAndKeepsInsertionOrder() {
        CodeRack rack = new CodeRack();
        Probe a = new Probe("a");
        Probe b = new Probe("b");
        assertSame(a, rack.insertCodelet(a));
        rack.addCodelet(b);
        rack.insertCodelet(a);
        assertEquals(List.of(a, b), rack.getAllCodelets());
        rack.getAllCodelets().clear();
        assertEquals(2, rack.getAllCodelets().size(), "a snapshot");
        assertThrows(NullPointerException.class, () -> rack.insertCodelet(null));
    }

    @Test
    void createCodeletWiresItsMemoriesAndActivation() {
        CodeRack rack = new CodeRack();
        MemoryObject in = new MemoryObject("IN", new SimulatedClock());
        MemoryObject out = new MemoryObject("OUT", new SimulatedClock());
        MemoryObject br = new MemoryObject("BR", new SimulatedClock());
        Probe p = new Probe("p");
        assertSame(p, rack.createCodelet(0.4, List.of(br), List.of(in), List.of(out), p));
        assertEquals(0.4, p.getActivation());
        assertEquals(List.of(in), p.getInputs());
        assertEquals(List.of(out), p.getOutputs());
        assertEquals(List.of(br), p.getBroadcast());
        assertEquals(List.of(p), rack.getAllCodelets());
        Probe q = new Probe("q");
        rack.createCodelet(3.0, List.of(), List.of(), List.of(), q); // out of bounds: clamped and logged
        assertEquals(1.0, q.getActivation());
    }

    @Test
    void destroyRemovesAndSetAllReplaces() {
        CodeRack rack = new CodeRack();
        Probe a = new Probe("a");
        Probe b = new Probe("b");
        rack.insertCodelet(a);
        rack.insertCodelet(b);
        rack.destroyCodelet(a);
        assertEquals(List.of(b), rack.getAllCodelets());
        rack.setAllCodelets(List.of(a, a, b));
        assertEquals(List.of(a, b), rack.getAllCodelets(), "a codelet is in a rack once");
    }

    @Test
    void shutDownOfARackThatNeverStartedIsImmediate() {
        CodeRack rack = new CodeRack();
        rack.insertCodelet(new Probe("idle"));
        assertTrue(rack.shutDown());
    }
}
