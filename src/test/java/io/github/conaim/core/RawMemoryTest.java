package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class RawMemoryTest {

    @Test
    void idsAreGivenInCreationOrderFromZero() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryObject a = rm.createMemoryObject("A");
        MemoryContainer b = rm.createMemoryContainer("B");
        MemoryObject c = rm.createMemoryObject("C", 3);
        MemoryObject d = new MemoryObject();
        rm.addMemory(d);
        assertEquals(0L, a.getId());
        assertEquals(1L, b.getId());
        assertEquals(2L, c.getId());
        assertEquals(3L, d.getId());
        assertEquals(List.of(a, b, c, d), rm.getAllMemoryObjects());
        assertEquals(4, rm.size());
    }

    @Test
    void anExistingIdIsKeptAndDoesNotConsumeOne() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryObject given = new MemoryObject();
        given.setId(100L);
        rm.addMemory(given);
        assertEquals(100L, given.getId());
        assertEquals(0L, rm.createMemoryObject("N").getId());
    }

    @Test
    void idsArePerRawMemorySoTwoMindsNumberAlike() {
        RawMemory one = new RawMemory(new SimulatedClock());
        RawMemory two = new RawMemory(new SimulatedClock());
        one.createMemoryObject("A");
        assertEquals(0L, two.createMemoryObject("A").getId());
    }

    @Test
    void createdMemoriesUseTheRawMemorysClock() {
        SimulatedClock clock = new SimulatedClock(250);
        RawMemory rm = new RawMemory(clock);
        MemoryObject withInfo = rm.createMemoryObject("A", "x");
        assertEquals("x", withInfo.getI());
        assertEquals(250L, withInfo.getTimestamp(), "the initial information is timestamped at creation");
        MemoryObject empty = rm.createMemoryObject("B");
        assertEquals("", empty.getI(), "as CST's raw memory, a memory created without information holds \"\"");
        assertEquals(250L, empty.getTimestamp());
        clock.advance(50);
        empty.setI(1);
        assertEquals(300L, empty.getTimestamp());
        MemoryContainer mc = rm.createMemoryContainer("C");
        mc.setI("c", 0.5);
        assertEquals(300L, mc.getTimestamp(0));
        assertSame(clock, rm.getClock());
    }

    @Test
    @SuppressWarnings("deprecation") // CST's older names are kept on purpose
    void addedMemoriesMoveToTheRawMemorysClock() {
        // CST code builds memories with new MemoryObject(); in a stepped mind they must not read the wall clock
        SimulatedClock clock = new SimulatedClock(40);
        RawMemory rm = new RawMemory(clock);
        MemoryObject mo = new MemoryObject();
        MemoryContainer mc = new MemoryContainer("MC");
        mc.setI("early", 0.1);
        rm.addMemory(mo);
        rm.addMemoryObject(mc);
        mo.setI(1);
        mc.setI("late", 0.2);
        mc.setI("early2", 0);
        assertEquals(40L, mo.getTimestamp());
        assertEquals(40L, mc.getTimestamp(0));
        assertEquals(40L, mc.getTimestamp(1));
    }

    @Test
    void getAllOfTypeComparesNamesIgnoringCase() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryObject a = rm.createMemoryObject("Sonar");
        rm.createMemoryObject("Laser");
        MemoryObject c = rm.createMemoryObject("SONAR");
        rm.addMemory(new MemoryObject()); // no name
        assertEquals(List.of(a, c), rm.getAllOfType("sonar"));
        assertTrue(rm.getAllOfType("none").isEmpty());
        assertTrue(rm.getAllOfType(null).isEmpty());
    }

    @Test
    void destroySetAllAndShutDown() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryObject a = rm.createMemoryObject("A");
        MemoryObject b = rm.createMemoryObject("B");
        rm.destroyMemoryObject(a);
        assertEquals(List.of(b), rm.getAllMemoryObjects());
        MemoryObject x = new MemoryObject();
        MemoryObject y = new MemoryObject();
        rm.setAllMemoryObjects(List.of(x, y));
        assertEquals(List.of(x, y), rm.getAllMemoryObjects());
        assertEquals(2L, x.getId(), "ids keep counting: they are never reused");
        java.io.ByteArrayOutputStream printed = new java.io.ByteArrayOutputStream();
        rm.printContent(new java.io.PrintStream(printed, true, java.nio.charset.StandardCharsets.UTF_8));
        assertEquals(2, printed.toString(java.nio.charset.StandardCharsets.UTF_8).lines()
                .filter(l -> l.startsWith("MemoryObject [idmemoryobject=")).count(), "one line per memory, as CST");
        rm.shutDown();
        assertEquals(0, rm.size());
        assertThrows(NullPointerException.class, () -> rm.addMemory(null));
    }

    @Test
    void getAllMemoryObjectsIsASnapshot() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        rm.createMemoryObject("A");
        rm.getAllMemoryObjects().clear();
        assertEquals(1, rm.size());
    }

    @Test
    void defaultRawMemoryIsOnTheSystemClock() {
        assertSame(SystemClock.INSTANCE, new RawMemory().getClock());
    }
}
