package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The deterministic stepped mode: one call, one cognitive cycle, no threads. */
class SteppedModeTest {

    @Test
    void oneStepRunsEveryCodeletOnceInPhaseOrderStableWithinAPhase() {
        Mind mind = Mind.stepped(100);
        List<String> trace = new ArrayList<>();
        // inserted out of order on purpose
        mind.insertCodelet(new Probe("motor", trace, () -> { }), CyclePhase.MOTOR);
        mind.insertCodelet(new Probe("free1", trace, () -> { }));
        mind.insertCodelet(new Probe("attention", trace, () -> { }), CyclePhase.ATTENTION);
        mind.insertCodelet(new Probe("sonar", trace, () -> { }), CyclePhase.SENSING);
        mind.insertCodelet(new Probe("behaviourA", trace, () -> { }), CyclePhase.BEHAVIOR);
        mind.insertCodelet(new Probe("laser", trace, () -> { }), CyclePhase.SENSING);
        mind.insertCodelet(new Probe("learner", trace, () -> { }), CyclePhase.LEARNING);
        mind.insertCodelet(new Probe("free2", trace, () -> { }), CyclePhase.UNSPECIFIED);
        mind.insertCodelet(new Probe("featureMap", trace, () -> { }), CyclePhase.PERCEPTION);
        mind.insertCodelet(new Probe("behaviourB", trace, () -> { }), CyclePhase.BEHAVIOR);
        List<String> expected = List.of("sonar", "laser", "featureMap", "attention", "learner",
                "behaviourA", "behaviourB", "motor", "free1", "free2");
        mind.step();
        assertEquals(expected, trace);
        trace.clear();
        mind.step();
        assertEquals(expected, trace);
        List<String> order = new ArrayList<>();
        mind.getSteppedOrder().forEach(c -> order.add(c.getName()));
        assertEquals(expected, order);
    }

    @Test
    void accessMemoryObjectsRunsOnceOnFirstUseThenActivationEveryCycle() {
        Mind mind = Mind.stepped(100);
        Probe p = new Probe("p");
        mind.insertCodelet(p);
        assertEquals(0, p.accessCount.get(), "not at insertion");
        for (int i = 0; i < 5; i++) {
            mind.step();
        }
        assertEquals(1, p.accessCount.get());
        assertEquals(5, p.activationCount.get());
        assertEquals(5, p.procCount.get());
    }

    @Test
    void disabledCodeletsAreSkippedUntilReEnabled() {
        Mind mind = Mind.stepped(100);
        Probe p = new Probe("p");
        Probe q = new Probe("q");
        mind.insertCodelet(p);
        mind.insertCodelet(q);
        p.setEnabled(false);
        mind.step();
        mind.step();
        assertEquals(0, p.activationCount.get());
        assertEquals(0, p.accessCount.get());
        assertEquals(2, q.procCount.get());
        p.setEnabled(true);
        mind.step();
        assertEquals(1, p.procCount.get());
    }

    @Test
    void aCodeletThatDoesNotLoopRunsOnce() {
        Mind mind = Mind.stepped(100);
        Probe once = new Probe("once");
        once.setLoop(false);
        mind.insertCodelet(once);
        for (int i = 0; i < 4; i++) {
            mind.step();
        }
        assertEquals(1, once.procCount.get());
        assertEquals(1, once.activationCount.get());
    }

    @Test
    void aNonLoopingCodeletBelowThresholdStillCountsAsRun() throws Exception {
        Mind mind = Mind.stepped(100);
        Probe once = new Probe("once");
        once.setLoop(false);
        once.setThreshold(0.5);
        mind.insertCodelet(once);
        mind.step();
        once.activationToSet = 1.0;
        mind.step();
        assertEquals(1, once.activationCount.get());
        assertEquals(0, once.procCount.get());
    }

    @Test
    void publishSubscribeRunsInTheCycleOfTheChangeWhenLaterInTheOrder() {
        Mind mind = Mind.stepped(100);
        MemoryObject percept = mind.createMemoryObject("PERCEPT", 0);
        int[] cycle = {0};
        mind.insertCodelet(new Probe("writer", () -> {
            if (cycle[0] == 2 || cycle[0] == 5) {
                percept.setI(cycle[0]);
            }
        }), CyclePhase.PERCEPTION);
        List<Integer> ranAt = new ArrayList<>();
        Probe subscriber = new Probe("subscriber", () -> ranAt.add(cycle[0]));
        subscriber.addInput(percept);
        subscriber.setIsMemoryObserver(true);
        mind.insertCodelet(subscriber, CyclePhase.BEHAVIOR);
        for (cycle[0] = 0; cycle[0] < 8; cycle[0]++) {
            mind.step();
        }
        assertEquals(List.of(2, 5), ranAt);
    }

    @Test
    void publishSubscribeRunsInTheNextCycleWhenEarlierInTheOrder() {
        Mind mind = Mind.stepped(100);
        MemoryObject command = mind.createMemoryObject("COMMAND", 0);
        int[] cycle = {0};
        List<Integer> ranAt = new ArrayList<>();
        Probe subscriber = new Probe("subscriber", () -> ranAt.add(cycle[0]));
        subscriber.addInput(command);
        subscriber.setIsMemoryObserver(true);
        mind.insertCodelet(subscriber, CyclePhase.SENSING);
        mind.insertCodelet(new Probe("writer", () -> {
            if (cycle[0] == 1) {
                command.setI(1);
                command.setI(2); // two changes in a cycle: one run
            }
        }), CyclePhase.MOTOR);
        for (cycle[0] = 0; cycle[0] < 5; cycle[0]++) {
            mind.step();
        }
        assertEquals(List.of(2), ranAt);
    }

    @Test
    void aThrowingCodeletFailsTheCycleNamingIt() {
        Mind mind = Mind.stepped(100);
        Probe before = new Probe("before");
        Probe after = new Probe("after");
        int[] calls = {0};
        IllegalStateException boom = new IllegalStateException("boom");
        mind.insertCodelet(before, CyclePhase.SENSING);
        mind.insertCodelet(new Probe("Exploder", () -> {
            if (++calls[0] == 3) {
                throw boom;
            }
        }), CyclePhase.ATTENTION);
        mind.insertCodelet(after, CyclePhase.MOTOR);
        mind.step();
        mind.step();
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertEquals("Exploder", e.getCodeletName());
        assertEquals(3, e.getCycle());
        assertSame(boom, e.getCause());
        assertTrue(e.getMessage().contains("'Exploder'") && e.getMessage().contains("cycle 3")
                && e.getMessage().contains("t=200"), e.getMessage());
        assertEquals(3, before.procCount.get());
        assertEquals(2, after.procCount.get(), "the rest of a failed cycle does not run");
        assertEquals(200L, mind.getClock().millis(), "a failed cycle does not advance the clock");
        mind.step(); // the mind can go on
        assertEquals(3, after.procCount.get());
        assertEquals(300L, mind.getClock().millis());
    }

    /** Java lets a codelet throw a checked exception without declaring it; the cycle still names it. */
    @SuppressWarnings("unchecked")
    private static <T extends Throwable> void sneakyThrow(Throwable t) throws T {
        throw (T) t;
    }

    @Test
    void aCheckedExceptionThrownSneakilyAlsoNamesTheCodelet() {
        Mind mind = Mind.stepped(100);
        mind.insertCodelet(new Probe("Sneaky", () -> sneakyThrow(new java.io.IOException("disk"))));
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertEquals("Sneaky", e.getCodeletName());
        assertInstanceOf(java.io.IOException.class, e.getCause());
    }

    @Test
    void aFailureInCalculateActivationOrAccessAlsoNamesTheCodelet() {
        Mind mind = Mind.stepped(100);
        mind.insertCodelet(new Codelet() {
            { setName("BadAccess"); }
            @Override public void accessMemoryObjects() {
                throw new IllegalArgumentException("no memory");
            }
            @Override public void calculateActivation() { }
            @Override public void proc() { }
        });
        assertEquals("BadAccess", assertThrows(CodeletFailedException.class, mind::step).getCodeletName());
    }

    @Test
    void eachStepAdvancesTheClockByThePeriodAfterTheCycle() {
        Mind mind = Mind.stepped(100);
        MemoryObject t = mind.createMemoryObject("T", -1L);
        List<Long> seen = new ArrayList<>();
        mind.insertCodelet(new Probe("stamp", () -> {
            seen.add(mind.getClock().millis());
            t.setI(0L);
        }));
        for (int i = 0; i < 4; i++) {
            mind.step();
            assertEquals(100L * i, t.getTimestamp(), "a memory written in a cycle bears the cycle's time");
        }
        assertEquals(List.of(0L, 100L, 200L, 300L), seen);
        assertEquals(400L, mind.getClock().millis());
        assertEquals(4, mind.getCycleCount());
        Mind slow = Mind.stepped(250);
        slow.step();
        slow.step();
        assertEquals(500L, slow.getClock().millis());
    }

    @Test
    void stepAtRunsAtTheGivenTimeWithoutAdvancing() {
        Mind mind = Mind.stepped(100);
        MemoryObject t = mind.createMemoryObject("T");
        mind.insertCodelet(new Probe("stamp", () -> t.setI(mind.getClock().millis())));
        mind.stepAt(1234);
        assertEquals(1234L, t.getI());
        assertEquals(1234L, t.getTimestamp());
        assertEquals(1234L, mind.getClock().millis());
        mind.stepAt(1234); // the same time again is allowed
        mind.stepAt(2000);
        assertEquals(2000L, t.getTimestamp());
        assertThrows(IllegalArgumentException.class, () -> mind.stepAt(1999));
        assertEquals(3, mind.getCycleCount());
        mind.step(); // at 2000, then 2100
        assertEquals(2100L, mind.getClock().millis());
    }

    @Test
    void stepAtNeedsASimulatedClock() {
        Mind wall = new Mind();
        assertThrows(IllegalStateException.class, () -> wall.stepAt(5));
        wall.step(); // a cycle on the system clock runs; the clock is left alone
        assertEquals(1, wall.getCycleCount());
    }

    @Test
    void codeletsPutInTheCodeRackDirectlyRunLastOnTheMindsClock() {
        Mind mind = Mind.stepped(100);
        List<String> trace = new ArrayList<>();
        Probe direct = new Probe("direct", trace, () -> { });
        mind.insertCodelet(new Probe("motor", trace, () -> { }), CyclePhase.MOTOR);
        mind.getCodeRack().insertCodelet(direct); // CST style
        mind.insertCodelet(new Probe("sensing", trace, () -> { }), CyclePhase.SENSING);
        mind.step();
        assertEquals(List.of("sensing", "motor", "direct"), trace);
        assertSame(mind.getClock(), direct.getMindClock());
        mind.getCodeRack().destroyCodelet(direct);
        trace.clear();
        mind.step();
        assertEquals(List.of("sensing", "motor"), trace);
    }

    @Test
    void codeletsInsertedDuringACycleRunFromTheNextOne() {
        Mind mind = Mind.stepped(100);
        Probe late = new Probe("late");
        mind.insertCodelet(new Probe("spawner", () -> {
            if (late.getMindClock() != mind.getClock()) {
                mind.insertCodelet(late, CyclePhase.SENSING);
            }
        }), CyclePhase.MOTOR);
        mind.step();
        assertEquals(0, late.procCount.get());
        mind.step();
        assertEquals(1, late.procCount.get());
    }
}
