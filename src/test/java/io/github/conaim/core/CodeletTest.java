package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import org.junit.jupiter.api.Test;

class CodeletTest {

    private static MemoryObject mo(String name) {
        return new MemoryObject(name, new SimulatedClock());
    }

    // ---------------------------------------------------------------- activation and threshold

    @Test
    void activationAndThresholdStartAtZero() {
        Probe c = new Probe("p");
        assertEquals(0.0, c.getActivation());
        assertEquals(0.0, c.getThreshold());
    }

    @Test
    void activationInsideTheBoundsIsKept() throws Exception {
        Probe c = new Probe("p");
        for (double v : new double[] {0.0, 0.3, 1.0}) {
            c.setActivation(v);
            assertEquals(v, c.getActivation());
        }
    }

    @Test
    void activationAboveOneIsClampedThenReported() {
        Probe c = new Probe("p");
        CodeletActivationBoundsException e =
                assertThrows(CodeletActivationBoundsException.class, () -> c.setActivation(1.5));
        assertEquals(1.0, c.getActivation());
        assertTrue(e.getMessage().contains("Codelet activation set to value > 1.0"), e.getMessage());
        assertTrue(e.getMessage().contains("'p'") && e.getMessage().contains("1.5"), e.getMessage());
    }

    @Test
    void activationBelowZeroOrNanIsClampedToZeroThenReported() throws Exception {
        Probe c = new Probe("p");
        c.setActivation(0.5);
        CodeletActivationBoundsException e =
                assertThrows(CodeletActivationBoundsException.class, () -> c.setActivation(-0.2));
        assertEquals(0.0, c.getActivation());
        assertTrue(e.getMessage().contains("Codelet activation set to value < 0.0"), e.getMessage());
        c.setActivation(0.5);
        assertThrows(CodeletActivationBoundsException.class, () -> c.setActivation(Double.NaN));
        assertEquals(0.0, c.getActivation());
        c.setActivation(0.5);
        assertThrows(CodeletActivationBoundsException.class, () -> c.setActivation(Double.POSITIVE_INFINITY));
        assertEquals(1.0, c.getActivation());
    }

    @Test
    void thresholdBoundsAreCheckedAndClampedTheSameWay() throws Exception {
        Probe c = new Probe("q");
        c.setThreshold(0.7);
        assertEquals(0.7, c.getThreshold());
        CodeletThresholdBoundsException hi =
                assertThrows(CodeletThresholdBoundsException.class, () -> c.setThreshold(2.0));
        assertEquals(1.0, c.getThreshold());
        assertTrue(hi.getMessage().contains("Codelet threshold set to value > 1.0"), hi.getMessage());
        CodeletThresholdBoundsException lo =
                assertThrows(CodeletThresholdBoundsException.class, () -> c.setThreshold(-1.0));
        assertEquals(0.0, c.getThreshold());
        assertTrue(lo.getMessage().contains("Codelet threshold set to value < 0.0"), lo.getMessage());
        c.setThreshold(0.7);
        assertThrows(CodeletThresholdBoundsException.class, () -> c.setThreshold(Double.NaN));
        assertEquals(0.0, c.getThreshold());
    }

    @Test
    void procRunsOnlyWhenActivationReachesTheThreshold() throws Exception {
        Mind mind = Mind.stepped(100);
        Probe c = new Probe("gate");
        c.setThreshold(0.5);
        mind.insertCodelet(c);
        c.activationToSet = 0.49;
        mind.step();
        assertEquals(1, c.activationCount.get(), "the activation is computed every cycle");
        assertEquals(0, c.procCount.get());
        c.activationToSet = 0.5; // equal to the threshold: acts
        mind.step();
        assertEquals(1, c.procCount.get());
        c.activationToSet = 1.0;
        mind.step();
        assertEquals(2, c.procCount.get());
        c.setThreshold(1.0);
        c.activationToSet = 0.99;
        mind.step();
        assertEquals(2, c.procCount.get());
    }

    // ---------------------------------------------------------------- properties

    @Test
    void cstDefaults() {
        Probe c = new Probe("p");
        assertEquals(300L, c.getTimeStep());
        assertEquals(Codelet.DEFAULT_TIME_STEP, c.getTimeStep());
        assertTrue(c.shouldLoop());
        assertTrue(c.isLoop());
        assertTrue(c.getEnabled());
        assertTrue(c.isEnabled());
        assertFalse(c.getIsMemoryObserver());
        assertFalse(c.isPublishSubscribe());
        assertSame(SystemClock.INSTANCE, c.getMindClock());
        assertEquals(0, c.getFailureCount());
        assertNull(c.getLastFailure());
        assertFalse(c.isRunning());
    }

    @Test
    void timeStepLoopEnabledAreSettable() {
        Probe c = new Probe("p");
        c.setTimeStep(25);
        assertEquals(25L, c.getTimeStep());
        c.setTimeStep(0); // CST: run continuously
        assertEquals(0L, c.getTimeStep());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> c.setTimeStep(-1));
        assertTrue(e.getMessage().contains("'p'"), e.getMessage());
        c.setLoop(false);
        assertFalse(c.shouldLoop());
        c.setEnabled(false);
        assertFalse(c.getEnabled());
    }

    static final class NamedByClass extends Codelet {
        @Override public void accessMemoryObjects() { }
        @Override public void calculateActivation() { }
        @Override public void proc() { }
    }

    @Test
    void defaultNameIsTheClassNameAndNeverEmpty() {
        assertEquals("NamedByClass", new NamedByClass().getName());
        Codelet anonymous = new Codelet() {
            @Override public void accessMemoryObjects() { }
            @Override public void calculateActivation() { }
            @Override public void proc() { }
        };
        assertFalse(anonymous.getName().isEmpty(), "an anonymous codelet needs a usable name in errors");
        assertTrue(anonymous.getName().startsWith(CodeletTest.class.getName()), anonymous.getName());
        anonymous.setName("Mine");
        assertEquals("Mine", anonymous.getName());
        assertTrue(anonymous.toString().contains("Mine"));
        assertThrows(NullPointerException.class, () -> anonymous.setName(null));
    }

    @Test
    void threadNameIsTheCallersThread() {
        assertEquals(Thread.currentThread().getName(), new Probe("p").getThreadName());
    }

    @Test
    void mindClockIsSetOnInsertion() {
        Mind mind = Mind.stepped(100);
        Probe c = new Probe("p");
        mind.insertCodelet(c);
        assertSame(mind.getClock(), c.getMindClock());
        assertThrows(NullPointerException.class, () -> c.setMindClock(null));
    }

    // ---------------------------------------------------------------- inputs, outputs, broadcast

    @Test
    void inputsAddRemoveSetAndLookUpByName() {
        Probe c = new Probe("p");
        MemoryObject a = mo("Sonar");
        MemoryObject b = mo("LASER");
        MemoryObject a2 = mo("sonar");
        c.addInput(a);
        c.addInputs(List.of(b, a2));
        assertEquals(List.of(a, b, a2), c.getInputs());
        assertSame(a, c.getInput("SONAR"), "names are compared ignoring case, as CST");
        assertSame(b, c.getInput("laser"));
        assertNull(c.getInput("ground"));
        assertNull(c.getInput(null));
        assertSame(a, c.getInput("sonar", 0));
        assertSame(a2, c.getInput("sonar", 1));
        assertNull(c.getInput("sonar", 2));
        assertNull(c.getInput("sonar", -1));
        List<Memory> sonars = c.getInputsOfType("SONAR");
        assertEquals(List.of(a, a2), sonars);
        assertTrue(c.getInputsOfType("none").isEmpty());
        c.removesInput(a);
        assertEquals(List.of(b, a2), c.getInputs());
        c.removeFromInput(List.of(b, a2));
        assertTrue(c.getInputs().isEmpty());
        c.setInputs(List.of(a, b));
        assertEquals(List.of(a, b), c.getInputs());
        c.setInputs(List.of(a2));
        assertEquals(List.of(a2), c.getInputs());
        assertThrows(NullPointerException.class, () -> c.addInput(null));
    }

    @Test
    void outputsTwinMethods() {
        Probe c = new Probe("p");
        MemoryObject w = mo("Wheels");
        MemoryObject x = mo("X");
        MemoryObject w2 = mo("WHEELS");
        c.addOutput(w);
        c.addOutputs(List.of(x, w2));
        assertEquals(List.of(w, x, w2), c.getOutputs());
        assertSame(w, c.getOutput("wheels"));
        assertSame(w2, c.getOutput("wheels", 1));
        assertNull(c.getOutput("wheels", 2));
        assertEquals(List.of(w, w2), c.getOutputsOfType("Wheels"));
        c.removesOutput(x);
        assertEquals(List.of(w, w2), c.getOutputs());
        c.removeFromOutput(List.of(w, w2));
        assertTrue(c.getOutputs().isEmpty());
        c.setOutputs(List.of(x));
        assertEquals(List.of(x), c.getOutputs());
        assertNull(c.getOutput("nothing"));
    }

    @Test
    void broadcastTwinMethods() {
        Probe c = new Probe("p");
        MemoryObject g = mo("Goal");
        MemoryObject h = mo("goal");
        c.addBroadcast(g);
        c.addBroadcasts(List.of(h));
        assertEquals(List.of(g, h), c.getBroadcast());
        assertSame(g, c.getBroadcast("GOAL"));
        assertSame(h, c.getBroadcast("goal", 1));
        assertNull(c.getBroadcast("goal", 2));
        assertNull(c.getBroadcast("other"));
        c.removesBroadcast(g);
        assertEquals(List.of(h), c.getBroadcast());
        c.removeFromBroadcast(List.of(h));
        assertTrue(c.getBroadcast().isEmpty());
        c.setBroadcast(List.of(g, h));
        assertEquals(2, c.getBroadcast().size());
    }

    @Test
    void listsAreLiveAsInCst() {
        Probe c = new Probe("p");
        MemoryObject a = mo("A");
        MemoryObject b = mo("B");
        List<Memory> inputs = c.getInputs();
        inputs.add(a);
        assertSame(a, c.getInput("A"), "a memory added through the list is an input");
        inputs.add(0, b);
        assertEquals(List.of(b, a), c.getInputs());
        inputs.remove(b);
        assertEquals(List.of(a), c.getInputs());
        inputs.set(0, b);
        assertEquals(List.of(b), c.getInputs());
        inputs.clear();
        assertTrue(c.getInputs().isEmpty());
        c.getOutputs().add(a);
        assertSame(a, c.getOutput("A"));
        c.getBroadcast().add(b);
        assertSame(b, c.getBroadcast("B"));
        assertThrows(NullPointerException.class, () -> c.getInputs().add(null));
    }

    @Test
    void listIterationIsASnapshotThatSupportsRemove() {
        Probe c = new Probe("p");
        MemoryObject a = mo("A");
        MemoryObject b = mo("B");
        c.addInputs(List.of(a, b));
        List<Memory> seen = new ArrayList<>();
        for (Memory m : c.getInputs()) {
            seen.add(m);
            c.addInput(mo("late")); // changing the inputs while iterating is safe
        }
        assertEquals(List.of(a, b), seen);
        Iterator<Memory> it = c.getInputs().iterator();
        assertThrows(IllegalStateException.class, it::remove);
        it.next();
        it.remove();
        assertEquals(b, c.getInputs().get(0));
        c.getInputs().removeIf(m -> "late".equals(m.getName()));
        assertEquals(List.of(b), c.getInputs());
    }

    // ---------------------------------------------------------------- publish-subscribe wiring

    @Test
    void publishSubscribeObservesInputsAndBroadcastsPresentAndFuture() {
        Probe c = new Probe("ps");
        MemoryObject before = mo("BEFORE");
        MemoryObject goal = mo("GOAL");
        c.addInput(before);
        c.addBroadcast(goal);
        c.setIsMemoryObserver(true);
        assertTrue(c.getIsMemoryObserver());
        MemoryObject after = mo("AFTER");
        c.addInput(after);
        MemoryObject viaList = mo("LIST");
        c.getInputs().add(viaList);
        Mind mind = Mind.stepped(100);
        mind.insertCodelet(c);
        mind.step();
        assertEquals(0, c.procCount.get(), "no change, no run");
        for (MemoryObject m : List.of(before, after, viaList, goal)) {
            m.setI("x");
            mind.step();
        }
        assertEquals(4, c.procCount.get());
        mind.step();
        assertEquals(4, c.procCount.get());
    }

    @Test
    void removedInputsAreNoLongerObserved() {
        Probe c = new Probe("ps");
        MemoryObject a = mo("A");
        MemoryObject twice = mo("T");
        c.setPublishSubscribe(true);
        c.addInputs(List.of(a, twice, twice));
        Mind mind = Mind.stepped(100);
        mind.insertCodelet(c);
        c.removesInput(a);
        a.setI(1);
        mind.step();
        assertEquals(0, c.procCount.get());
        c.removesInput(twice); // still an input once: still observed
        twice.setI(1);
        mind.step();
        assertEquals(1, c.procCount.get());
        c.getInputs().remove(twice);
        twice.setI(2);
        mind.step();
        assertEquals(1, c.procCount.get());
    }

    @Test
    void turningPublishSubscribeOffRunsEveryCycleAgain() {
        Probe c = new Probe("ps");
        MemoryObject a = mo("A");
        c.addInput(a);
        c.setIsMemoryObserver(true);
        Mind mind = Mind.stepped(100);
        mind.insertCodelet(c);
        mind.step();
        assertEquals(0, c.procCount.get());
        c.setIsMemoryObserver(false);
        mind.step();
        mind.step();
        assertEquals(2, c.procCount.get());
        a.setI(1); // no longer observed
        c.setIsMemoryObserver(true);
        mind.step();
        assertEquals(2, c.procCount.get(), "a change made while not observing is not a pending run");
    }

    // ---------------------------------------------------------------- CST's missing-memory rule

    /** Needs an input named SENSOR; CST style lookup by type and index. */
    static final class NeedsSensor extends Codelet {
        Memory sensor;
        int procs;

        @Override
        public void accessMemoryObjects() {
            sensor = getInput("SENSOR", 0);
        }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            procs++;
            sensor.getI(); // would throw if the memory had not been found
        }
    }

    @Test
    void aMissingMemoryStopsTheRunUntilItExists() {
        Mind mind = Mind.stepped(100);
        NeedsSensor c = new NeedsSensor();
        mind.insertCodelet(c);
        mind.step();
        mind.step();
        assertEquals(0, c.procs, "without its input the codelet does not act");
        assertFalse(c.getEnabled(), "as CST, the miss disables the codelet");
        c.addInput(mind.createMemoryObject("sensor", 1.0));
        mind.step();
        assertEquals(1, c.procs);
        assertTrue(c.getEnabled(), "as CST, the lookup that finds enables it again");
        mind.step();
        assertEquals(2, c.procs);
    }

    @Test
    void lookupsOutsideAccessDoNotStopTheRun() {
        Mind mind = Mind.stepped(100);
        int[] procs = {0};
        Codelet c = new Codelet() {
            @Override public void accessMemoryObjects() { }
            @Override public void calculateActivation() { }
            @Override public void proc() {
                procs[0]++;
                getInput("OPTIONAL", 0); // optional input looked up in proc
            }
        };
        mind.insertCodelet(c);
        mind.step();
        mind.step();
        assertEquals(2, procs[0]);
    }
}
