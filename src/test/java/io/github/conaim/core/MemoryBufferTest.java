package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;

class MemoryBufferTest {

    @Test
    void putKeepsTheNewestAndDestroysTheOldestInTheRawMemory() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryBuffer buffer = new MemoryBuffer(2, rm);
        MemoryObject a = rm.createMemoryObject("A", 1);
        MemoryObject b = rm.createMemoryObject("B", 2);
        MemoryObject c = rm.createMemoryObject("C", 3);
        buffer.put(a);
        buffer.put(b);
        assertSame(a, buffer.getOldest());
        assertSame(b, buffer.getMostRecent());
        buffer.put(c);
        assertEquals(List.of(b, c), buffer.getAll());
        assertEquals(List.of(b, c), rm.getAllMemoryObjects(), "a was destroyed to make room");
    }

    @Test
    void putListMakesRoomWithoutDestroying() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryBuffer buffer = new MemoryBuffer(2, rm);
        MemoryObject a = rm.createMemoryObject("A", 1);
        MemoryObject b = rm.createMemoryObject("B", 2);
        MemoryObject c = rm.createMemoryObject("C", 3);
        buffer.putList(List.of(a, b, c));
        assertEquals(List.of(b, c), buffer.get());
        assertEquals(3, rm.size(), "as CST, putList leaves the raw memory alone");
    }

    @Test
    void popRemoveAndClear() {
        RawMemory rm = new RawMemory(new SimulatedClock());
        MemoryBuffer buffer = new MemoryBuffer(5, rm);
        MemoryObject a = rm.createMemoryObject("A", 1);
        MemoryObject b = rm.createMemoryObject("B", 2);
        MemoryObject c = rm.createMemoryObject("C", 3);
        buffer.putList(List.of(a, b, c));
        assertSame(a, buffer.pop());
        assertEquals(3, rm.size(), "pop only takes it out of the buffer");
        assertTrue(buffer.remove(b));
        assertFalse(rm.getAllMemoryObjects().contains(b));
        buffer.clear();
        assertEquals(0, buffer.size());
        assertEquals(List.of(a), rm.getAllMemoryObjects());
        assertNull(buffer.getOldest());
        assertNull(buffer.getMostRecent());
        assertThrows(IndexOutOfBoundsException.class, buffer::pop);
    }

    @Test
    void aBufferWithoutRawMemoryWorksAlone() {
        MemoryBuffer buffer = new MemoryBuffer(1, null);
        buffer.put(new MemoryObject());
        buffer.put(new MemoryObject());
        assertEquals(1, buffer.size());
        assertTrue(buffer.remove(buffer.getOldest()));
        buffer.clear();
    }

    @Test
    void printStatusPrintsAsCst() {
        MemoryBuffer buffer = new MemoryBuffer(3, null);
        MemoryObject mo = new MemoryObject();
        mo.setName("m");
        buffer.put(mo);
        PrintStream saved = System.out;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            buffer.printStatus();
        } finally {
            System.setOut(saved);
        }
        String nl = System.lineSeparator();
        assertEquals("###### Memory Buffer ########" + nl
                + "# Content: [MemoryObject [idmemoryobject=null, timestamp=null, evaluation=0.0, I=null, name=m]]" + nl
                + "# Size: 1" + nl + "###############################" + nl, out.toString(StandardCharsets.UTF_8));
    }
}
