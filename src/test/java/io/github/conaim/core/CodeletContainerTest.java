package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class CodeletContainerTest {

    private static MemoryObject mo(String name, double eval, long time) {
        MemoryObject m = new MemoryObject(name, new SimulatedClock(time));
        m.setI(name);
        m.setEvaluation(eval);
        return m;
    }

    @Test
    void theGroupsListsAreTheUnionsAndEveryCodeletSharesThem() {
        Probe a = new Probe("a");
        Probe b = new Probe("b");
        MemoryObject in1 = mo("IN1", 0, 0);
        MemoryObject in2 = mo("IN2", 0, 0);
        MemoryObject out1 = mo("OUT1", 0, 0);
        MemoryObject br = mo("BR", 0, 0);
        a.addInput(in1);
        a.addOutput(out1);
        b.addInput(in2);
        b.addBroadcast(br);
        CodeletContainer group = new CodeletContainer(new ArrayList<>(List.of(a, b)), false);
        assertEquals(List.of(in1, in2), group.getInputs());
        assertEquals(List.of(out1), group.getOutputs());
        assertEquals(List.of(br), group.getBroadcast());
        assertSame(group.getInputs(), a.getInputs(), "each codelet is given the group's list itself");
        assertSame(group.getInputs(), b.getInputs());
        assertSame(b, group.getCodelet("b"));
        assertNull(group.getCodelet("c"));
        group.removeCodelet(a);
        assertEquals(List.of(in2), group.getInputs());
        assertEquals(List.of(), group.getOutputs());
        assertEquals(List.of(b), group.getAll());
    }

    @Test
    void asAMemoryItIsItsMostActiveCodelet() throws Exception {
        Probe a = new Probe("a");
        Probe b = new Probe("b");
        MemoryObject lowIn = mo("LOW", 0.2, 10);
        MemoryObject highIn = mo("HIGH", 0.7, 20);
        MemoryObject br = mo("BR", 0.9, 30);
        a.addInput(lowIn);
        b.addInput(highIn);
        CodeletContainer group = new CodeletContainer();
        group.addCodelet(a, false);
        group.addCodelet(b, false);
        a.setActivation(0.3);
        b.setActivation(0.3);
        assertSame(b, group.getI(), "the last of equal activations");
        assertEquals(0.3, group.getActivation());
        a.setActivation(0.8);
        assertSame(a, group.getI());
        assertEquals(0.8, group.getActivation());
        // a shares the group's inputs: LOW and HIGH; the greatest evaluation is HIGH's
        assertEquals(0.7, group.getEvaluation());
        assertEquals(20L, group.getTimestamp());
        b.addBroadcast(br); // joins b's list only: the group's broadcast list was given to b before
        group.setEvaluation(0.1);
        assertEquals(0.1, lowIn.getEvaluation());
        assertEquals(0.1, highIn.getEvaluation());
    }

    @Test
    void setIWritesEveryInputOncePerCodeletAndObserversSeeIt() {
        Probe a = new Probe("a");
        Probe b = new Probe("b");
        MemoryObject in1 = mo("IN1", 0, 0);
        MemoryObject in2 = mo("IN2", 0, 0);
        a.addInput(in1);
        b.addInput(in2);
        CodeletContainer group = new CodeletContainer(new ArrayList<>(List.of(a, b)), false);
        AtomicInteger notified = new AtomicInteger();
        group.addMemoryObserver(notified::incrementAndGet);
        assertEquals(-1, group.setI("x"));
        assertEquals("x", in1.getI());
        assertEquals("x", in2.getI());
        assertEquals(4, notified.get(), "2 codelets sharing 2 inputs: 4 writes, as CST");
        group.setName("G");
        assertEquals("G", group.getName());
        group.setType("H");
        assertEquals("H", group.getName());
        group.setId(7L);
        assertEquals(7L, group.getId());
    }
}
