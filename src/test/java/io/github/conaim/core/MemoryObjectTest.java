package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class MemoryObjectTest {

    @Test
    void newMemoryObjectHoldsNothingWithEvaluationZero() {
        MemoryObject mo = new MemoryObject();
        assertNull(mo.getI());
        assertNull(mo.getTimestamp());
        assertEquals(0.0, mo.getEvaluation());
        assertNull(mo.getName());
        assertNull(mo.getId());
        assertSame(SystemClock.INSTANCE, mo.getClock());
    }

    @Test
    void setIStoresTheInformationAndStampsTheClockTime() {
        SimulatedClock clock = new SimulatedClock(1000);
        MemoryObject mo = new MemoryObject("DIST", clock);
        assertEquals(-1, mo.setI(0.5), "memory objects answer -1, as in CST");
        assertEquals(0.5, mo.getI());
        assertEquals(1000L, mo.getTimestamp());
        clock.advance(100);
        assertEquals(1000L, mo.getTimestamp(), "the timestamp is the time of the write, not of the read");
        mo.updateI(0.7);
        assertEquals(0.7, mo.getI());
        assertEquals(1100L, mo.getTimestamp());
    }

    @Test
    void setTimestampOverridesTheTimeOfTheLastWrite() {
        MemoryObject mo = new MemoryObject("X", new SimulatedClock(5));
        mo.setI("a");
        mo.setTimestamp(42L);
        assertEquals(42L, mo.getTimestamp());
        mo.setI("b");
        assertEquals(5L, mo.getTimestamp());
    }

    @Test
    void setClockChangesTheClockOfLaterWrites() {
        MemoryObject mo = new MemoryObject("X", new SimulatedClock(5));
        mo.setI(1);
        mo.setClock(new SimulatedClock(900));
        assertEquals(5L, mo.getTimestamp());
        mo.setI(2);
        assertEquals(900L, mo.getTimestamp());
        assertThrows(NullPointerException.class, () -> mo.setClock(null));
        assertThrows(NullPointerException.class, () -> new MemoryObject("Y", null));
    }

    @Test
    @SuppressWarnings("deprecation") // CST's older names are kept on purpose
    void evaluationNameTypeAndIdAreSettable() {
        MemoryObject mo = new MemoryObject();
        mo.setEvaluation(0.25);
        assertEquals(0.25, mo.getEvaluation());
        mo.setName("A");
        assertEquals("A", mo.getName());
        mo.setType("B");
        assertEquals("B", mo.getName(), "setType is CST's alias of setName");
        mo.setId(7L);
        assertEquals(7L, mo.getId());
        mo.setIdmemoryobject(8L);
        assertEquals(8L, mo.getId());
        assertEquals(8L, mo.getIdmemoryobject());
    }

    @Test
    void observersAreToldOnceAfterEachWriteAndSeeTheNewValue() {
        MemoryObject mo = new MemoryObject("X", new SimulatedClock());
        List<Object> seen = new ArrayList<>();
        MemoryObserver obs = () -> seen.add(mo.getI());
        mo.addMemoryObserver(obs);
        mo.addMemoryObserver(obs); // registering twice is one registration
        mo.setI("a");
        mo.updateI("b");
        assertEquals(List.of("a", "b"), seen);
        mo.removeMemoryObserver(obs);
        mo.setI("c");
        assertEquals(List.of("a", "b"), seen);
    }

    @Test
    void evaluationAndTimestampChangesDoNotNotify() {
        MemoryObject mo = new MemoryObject("X", new SimulatedClock());
        AtomicInteger calls = new AtomicInteger();
        mo.addMemoryObserver(calls::incrementAndGet);
        mo.setEvaluation(0.3);
        mo.setTimestamp(3L);
        mo.setName("Y");
        assertEquals(0, calls.get());
    }

    @Test
    void nullObserverIsRejected() {
        assertThrows(NullPointerException.class, () -> new MemoryObject().addMemoryObserver(null));
    }

    private static MemoryObject filled(Object i, Double e, Long id, String name, Long t) {
        MemoryObject mo = new MemoryObject(name, new SimulatedClock());
        mo.setI(i);
        mo.setEvaluation(e);
        mo.setId(id);
        mo.setTimestamp(t);
        return mo;
    }

    @Test
    void equalityIsOverInformationEvaluationIdNameAndTimestamp() {
        MemoryObject a = filled("i", 0.5, 1L, "N", 10L);
        MemoryObject b = filled("i", 0.5, 1L, "N", 10L);
        assertEquals(a, b);
        assertEquals(b, a);
        assertEquals(a.hashCode(), b.hashCode());
        assertEquals(a, a);
        assertNotEquals(a, filled("j", 0.5, 1L, "N", 10L));
        assertNotEquals(a, filled("i", 0.6, 1L, "N", 10L));
        assertNotEquals(a, filled("i", 0.5, 2L, "N", 10L));
        assertNotEquals(a, filled("i", 0.5, 1L, "M", 10L));
        assertNotEquals(a, filled("i", 0.5, 1L, "N", 11L));
        assertNotEquals(a, filled("i", 0.5, 1L, "N", null));
        assertNotEquals(a, null);
        assertNotEquals(a, "i");
        assertEquals(filled(null, null, null, null, null), filled(null, null, null, null, null));
    }

    @Test
    void equalityIgnoresClockAndObservers() {
        MemoryObject a = filled("i", 0.5, 1L, "N", 10L);
        MemoryObject b = filled("i", 0.5, 1L, "N", 10L);
        b.setClock(new SimulatedClock(77));
        b.addMemoryObserver(() -> { });
        assertEquals(a, b);
    }

    @Test
    void toStringNamesEveryField() {
        String s = filled("info", 0.5, 3L, "NAME", 12L).toString();
        assertTrue(s.startsWith("MemoryObject [idmemoryobject=3, "), s); // CST's label
        assertTrue(s.contains("timestamp=12"), s);
        assertTrue(s.contains("evaluation=0.5"), s);
        assertTrue(s.contains("I=info"), s);
        assertTrue(s.contains("name=NAME"), s);
    }
}
