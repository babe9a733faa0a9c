package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryContainer.Policy;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The CST 1.6 behaviours the core follows, one test each, with expectations worked out by hand
 * from CST's sources and javadoc. Random draws use java.util.Random(0), whose first values are
 * nextInt(3): 0, 1, … and nextInt(4): 2, 3, 0.
 */
class CstBehaviourTest {

    /** A codelet written as CST subclasses are: it uses the protected fields directly. */
    static class FieldCodelet extends Codelet {
        int procs;

        @Override
        public void accessMemoryObjects() { }

        @Override
        public void calculateActivation() {
            activation = 0.75; // CST's protected field
        }

        @Override
        public void proc() {
            procs++;
            if (outputs != null && !outputs.isEmpty()) {
                outputs.get(0).setI("written through the field");
            }
        }
    }

    private static MemoryObject named(String name) {
        MemoryObject mo = new MemoryObject();
        mo.setName(name);
        return mo;
    }

    // ---------------------------------------------------------------- Codelet

    @Test
    void profilingIsAFlagAsInCst() {
        FieldCodelet c = new FieldCodelet();
        assertFalse(c.isProfiling());
        c.setProfiling(true);
        assertTrue(c.isProfiling());
        c.setProfiling(false);
        assertFalse(c.isProfiling());
    }

    @Test
    void toStringHasCstsFormat() throws Exception {
        FieldCodelet c = new FieldCodelet();
        c.setName("walker");
        c.setActivation(0.5);
        MemoryObject in = named("IN");
        c.addInput(in);
        assertEquals("Codelet [activation=0.5, name=walker, broadcast=[], inputs=[" + in + "], outputs=[]]",
                c.toString());
        c.setOutputs(null);
        assertEquals("Codelet [activation=0.5, name=walker, broadcast=[], inputs=[" + in + "], ]", c.toString(),
                "a null list is left out, as CST");
        for (int i = 0; i < 12; i++) {
            c.addBroadcast(named("B" + i));
        }
        assertTrue(c.toString().contains("name=B9") && !c.toString().contains("name=B10"), "at most 10 per list");
    }

    @Test
    void anIndexedLookupThatMissesDisablesTheCodeletAndAHitEnablesIt() {
        FieldCodelet c = new FieldCodelet();
        c.addOutput(named("OUT"));
        assertNull(c.getOutput("OUT", 1)); // only one OUT: index 1 misses
        assertFalse(c.getEnabled(), "CST: a miss clears enabled");
        assertSame(c.getOutputs().get(0), c.getOutput("out", 0));
        assertTrue(c.getEnabled(), "CST: a hit sets it again");
        assertNull(c.getInput("NONE", 0));
        assertFalse(c.getEnabled());
        c.setEnabled(true);
        assertTrue(c.getEnabled());
        c.setEnabled(false);
        assertSame(c.getOutputs().get(0), c.getOutput("OUT", 0));
        assertFalse(c.getEnabled(), "a hit does not undo the user's setEnabled(false)");
    }

    @Test
    void aCodeletDisabledByAMissIsStillRunSoThatItCanFindItsMemory() {
        Mind mind = Mind.stepped(100);
        MemoryObject out = mind.createMemoryObject("OUT", "");
        FieldCodelet c = new FieldCodelet() {
            @Override
            public void accessMemoryObjects() {
                getOutput("OUT", 0);
            }
        };
        mind.insertCodelet(c);
        mind.step();
        assertEquals(0, c.procs, "OUT is not an output yet: the run stops after accessMemoryObjects");
        assertFalse(c.getEnabled());
        c.addOutput(out);
        mind.step();
        assertEquals(1, c.procs);
        assertTrue(c.getEnabled());
        assertEquals(0.75, c.getActivation());
        assertEquals("written through the field", out.getI());
    }

    @Test
    void listSettersStoreTheListItselfAndAcceptNull() {
        FieldCodelet c = new FieldCodelet();
        List<Memory> mine = new ArrayList<>();
        c.setInputs(mine);
        assertSame(mine, c.getInputs(), "CST stores the list it is given");
        MemoryObject late = named("LATE");
        mine.add(late);
        assertSame(late, c.getInput("LATE"), "a memory added to the caller's list is an input");
        c.setInputs(null);
        c.setBroadcast(null);
        assertNull(c.getInputs());
        assertNull(c.getInput("LATE"));
        assertNull(c.getInput("LATE", 0));
        assertTrue(c.getInputsOfType("LATE").isEmpty());
        assertNull(c.getBroadcast("X"));
        c.addInput(late); // starts a new list
        assertEquals(List.of(late), c.getInputs());
    }

    @Test
    void strictListSettersRejectNullAndCopy() {
        FieldCodelet c = new FieldCodelet();
        c.setStrict(true);
        assertThrows(NullPointerException.class, () -> c.setInputs(null));
        assertThrows(NullPointerException.class, () -> c.setOutputs(null));
        assertThrows(NullPointerException.class, () -> c.setBroadcast(null));
        List<Memory> mine = new ArrayList<>(List.of(named("A")));
        c.setInputs(mine);
        assertNotSame(mine, c.getInputs());
        mine.add(named("B"));
        assertEquals(1, c.getInputs().size(), "a copy: later changes to the caller's list do not reach it");
    }

    @Test
    void stopClearsTheLoopFlagAndStartSetsItAgain() throws Exception {
        FieldCodelet c = new FieldCodelet();
        c.setTimeStep(1);
        c.start();
        assertTrue(c.isLoop());
        c.stop();
        assertFalse(c.isLoop(), "CST: stop() is setLoop(false)");
        assertTrue(c.join(5000));
        c.start();
        assertTrue(c.isLoop(), "a restart loops again");
        c.stop();
        assertTrue(c.join(5000));
        c.setLoop(false);
        c.stop();
        c.start();
        assertFalse(c.isLoop(), "a codelet set to run once stays so");
        c.stop();
        assertTrue(c.join(5000));
    }

    @Test
    void codeRackStopClearsEveryLoopFlagAndCreateCodeletAcceptsNullLists() {
        CodeRack rack = new CodeRack();
        FieldCodelet a = new FieldCodelet();
        List<Memory> in = List.of(named("I"));
        rack.createCodelet(0.5, null, in, null, a);
        assertSame(a, rack.getAllCodelets().get(0));
        assertEquals(0.5, a.getActivation());
        assertNull(a.getBroadcast());
        assertNull(a.getOutputs());
        assertSame(in, a.getInputs());
        rack.start();
        rack.stop();
        assertFalse(a.isLoop());
        rack.shutDown();
    }

    @Test
    void impendingAccessTakesBothLocksOrNeither() {
        FieldCodelet a = new FieldCodelet();
        FieldCodelet b = new FieldCodelet();
        assertTrue(a.impendingAccess(b));
        a.lock.unlock();
        b.lock.unlock();
        MemoryBuffer buffer = new MemoryBuffer(1, null);
        buffer.lock.lock();
        try {
            assertTrue(a.impendingAccessBuffer(buffer), "reentrant: this thread holds the buffer already");
            a.lock.unlock();
            buffer.lock.unlock();
        } finally {
            buffer.lock.unlock();
        }
    }

    @Test
    @Timeout(value = 10, unit = TimeUnit.SECONDS)
    void aCodeletIsARunnableWhoseRunStartsIt() throws Exception {
        CountDownLatch ran = new CountDownLatch(2);
        Codelet c = new FieldCodelet() {
            @Override
            public void proc() {
                ran.countDown();
            }
        };
        c.setTimeStep(1);
        Thread t = new Thread(c);
        t.start();
        t.join();
        assertTrue(ran.await(5, TimeUnit.SECONDS), "run() started the codelet's own loop");
        c.stop();
        assertTrue(c.join(5000));
    }

    // ---------------------------------------------------------------- MemoryContainer

    private static MemoryContainer tied(Policy policy, int n) {
        MemoryContainer mc = new MemoryContainer("TIED", new SimulatedClock());
        mc.setPolicy(policy);
        for (int i = 0; i < n; i++) {
            mc.setI(String.valueOf((char) ('a' + i)), 0.5);
        }
        mc.setSeed(0);
        return mc;
    }

    @Test
    void aMaxTieIsDrawnOnceAndKeptUntilTheNextWrite() {
        MemoryContainer mc = tied(Policy.MAX, 3);
        for (int k = 0; k < 5; k++) {
            assertEquals("a", mc.getI(), "Random(0).nextInt(3) = 0, kept over reads");
        }
        mc.setI("a", 0); // a write, even of the same information
        assertEquals("b", mc.getI(), "the next draw, nextInt(3) = 1");
        assertEquals("b", mc.getI());
        mc.get(1).setEvaluation(0.1); // a member's own setter: b leaves the tie
        assertEquals("a", mc.getI(), "b is no longer tied: redrawn among a and c, nextInt(2) = 0");
        mc.get(0).setEvaluation(0.5); // a member's own setter that changes nothing for the tie
        assertEquals("a", mc.getI());
        mc.setEvaluation(0.5, 0); // a write through the container
        assertEquals("c", mc.getI(), "nextInt(2) = 1: the second of a and c");
    }

    @Test
    void aMinTieIsKeptToo() {
        MemoryContainer mc = tied(Policy.MIN, 3);
        assertEquals("a", mc.getI());
        assertEquals("a", mc.getI());
        mc.setI("z", 0.9, "other"); // a new member, not in the tie, still a write
        assertEquals("b", mc.getI());
    }

    @Test
    void stablePoliciesRedrawAtEveryIndexedWrite() {
        MemoryContainer mc = tied(Policy.RANDOM_FLAT_STABLE, 4);
        assertEquals("c", mc.getI(), "Random(0).nextInt(4) = 2");
        assertEquals("c", mc.getI());
        mc.setI("a", 0.5, 0);
        assertEquals("d", mc.getI(), "nextInt(4) = 3");
        mc.setI("a", 0.5, 0);
        assertEquals("a", mc.getI(), "nextInt(4) = 0");
        mc.get(0).setEvaluation(0.0); // member setters do not redraw, as CST
        assertEquals("a", mc.getI());
    }

    @Test
    void proportionalStableKeepsItsDrawUntilAWrite() {
        MemoryContainer mc = tied(Policy.RANDOM_PROPORTIONAL_STABLE, 3);
        Object first = mc.getI();
        for (int k = 0; k < 20; k++) {
            assertEquals(first, mc.getI());
        }
        int changes = 0;
        Object before = first;
        for (int k = 0; k < 30; k++) {
            mc.setI("a", 0.5, 0);
            Object now = mc.getI();
            changes += now.equals(before) ? 0 : 1;
            before = now;
        }
        assertTrue(changes > 5, "every write redraws; 30 redraws among 3 changed the choice " + changes + " times");
    }

    @Test
    void anIndexedWritePastTheEndIsIgnoredUnlessStrict() {
        MemoryContainer mc = tied(Policy.MAX, 2);
        mc.setI("x", 5);
        mc.setI("x", 0.9, 2);
        mc.setEvaluation(0.9, 7);
        assertEquals(2, mc.size());
        assertEquals(0.5, mc.getEvaluation(0));
        assertEquals(0.5, mc.getEvaluation(1));
        mc.setStrict(true);
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setI("x", 5));
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setI("x", 0.9, 2));
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setEvaluation(0.9, 7));
    }

    @Test
    void addMakesTheMemoryTheLastOneAsCst() {
        MemoryContainer mc = new MemoryContainer("C");
        MemoryObject mo = named("M");
        mc.add(mo);
        assertSame(mo, mc.getLast());
    }

    // ---------------------------------------------------------------- MemoryObject, Mind, RawMemory

    @Test
    void memoryObjectToStringHasCstsLabel() {
        MemoryObject mo = new MemoryObject("NAME", new SimulatedClock(12));
        mo.setI("info");
        mo.setEvaluation(0.5);
        mo.setId(3L);
        assertEquals("MemoryObject [idmemoryobject=3, timestamp=12, evaluation=0.5, I=info, name=NAME]", mo.toString());
    }

    /** A CST mind subclass reaches its raw memory and code rack through the protected fields. */
    static final class FieldMind extends Mind {
        int memories() {
            return rawMemory.size();
        }

        int codelets() {
            return codeRack.getAllCodelets().size();
        }
    }

    @Test
    void mindsRawMemoryAndCodeRackAreProtectedFields() {
        FieldMind mind = new FieldMind();
        mind.createMemoryObject("A");
        mind.insertCodelet(new FieldCodelet());
        assertEquals(1, mind.memories());
        assertEquals(1, mind.codelets());
        assertNull(mind.getRawMemory().getAllOfType("A").get(0).getI(), "Mind.createMemoryObject(name) holds null, as CST");
    }

    @Test
    void rawMemorySetAllMemoriesAndDestroyMemory() {
        RawMemory rm = new RawMemory();
        MemoryObject a = named("A");
        MemoryObject b = named("B");
        b.setId(42L);
        rm.setAllMemories(List.of(a, b));
        assertEquals(2, rm.size());
        assertEquals(0L, a.getId(), "the first id of this raw memory");
        assertEquals(42L, b.getId(), "a memory that has an id keeps it");
        rm.destroyMemory(a);
        assertEquals(List.of(b), rm.getAllMemoryObjects());
        assertEquals("", rm.createMemoryObject("C").getI(), "RawMemory.createMemoryObject(name) holds \"\", as CST");
    }

    @Test
    void printContentPrintsEveryMemoryOnSystemOut() {
        RawMemory rm = new RawMemory(new SimulatedClock(7));
        MemoryObject a = rm.createMemoryObject("A", 1);
        MemoryObject b = rm.createMemoryObject("B", 2);
        PrintStream saved = System.out;
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(captured, true, StandardCharsets.UTF_8));
            rm.printContent();
        } finally {
            System.setOut(saved);
        }
        String nl = System.lineSeparator();
        assertEquals("MemoryObject [idmemoryobject=" + a.getId() + ", timestamp=7, evaluation=0.0, I=1, name=A]" + nl
                + "MemoryObject [idmemoryobject=" + b.getId() + ", timestamp=7, evaluation=0.0, I=2, name=B]" + nl,
                captured.toString(StandardCharsets.UTF_8));
    }

    @Test
    void registerMemoryByAnUnknownNameIsIgnoredUnlessStrict() {
        Mind mind = new Mind();
        mind.createMemoryGroup("G");
        mind.registerMemory("ghost", "G");
        assertTrue(mind.getMemoryGroupList("G").isEmpty());
        mind.setStrict(true);
        assertThrows(IllegalArgumentException.class, () -> mind.registerMemory("ghost", "G"));
    }
}
