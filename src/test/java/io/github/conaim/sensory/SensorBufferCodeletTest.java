package io.github.conaim.sensory;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.List;
import org.junit.jupiter.api.Test;

class SensorBufferCodeletTest {

    @Test
    void keepsTheLastFiftyByDefaultOldestDroppedFirst() {
        Mind mind = Mind.stepped(100);
        MemoryObject sensor = mind.createMemoryObject("SONAR");
        MemoryObject bufferMemory = mind.createMemoryObject("SONAR_BUFFER");
        SensorBufferCodelet<double[]> c = SensorBufferCodelet.ofRanges(sensor, bufferMemory,
                SensorBufferCodelet.DEFAULT_CAPACITY);
        mind.insertCodelet(c, CyclePhase.PERCEPTION);
        for (int i = 1; i <= 60; i++) {
            sensor.setI(new double[] {i});
            mind.step();
        }
        SensorBuffer<?> b = (SensorBuffer<?>) bufferMemory.getI();
        assertSame(c.getBuffer(), b);
        assertEquals(50, SensorBufferCodelet.DEFAULT_CAPACITY);
        assertEquals(50, b.size());
        assertEquals(60.0, ((double[]) b.get(0).value())[0]);
        assertEquals(59.0, ((double[]) b.get(1).value())[0]);
        assertEquals(11.0, ((double[]) b.get(49).value())[0]); // readings 1..10 were dropped
        List<? extends Snapshot<?>> all = b.toList();
        assertEquals(11.0, ((double[]) all.get(0).value())[0]);
        assertEquals(60.0, ((double[]) all.get(49).value())[0]);
        assertThrows(IndexOutOfBoundsException.class, () -> b.get(50));
        // reading i was written at the start of cycle i, at time (i - 1) * 100
        assertEquals(5900L, b.get(0).timestamp());
        assertEquals(5900L, bufferMemory.getTimestamp());
    }

    @Test
    void snapshotsAreDeepCopiesLaterWritesCannotChange() {
        Mind mind = Mind.stepped(100);
        MemoryObject sensor = mind.createMemoryObject("LASER");
        SensorBufferCodelet<double[]> c = SensorBufferCodelet.ofRanges(sensor, mind.createMemoryObject("B"), 3);
        mind.insertCodelet(c, CyclePhase.PERCEPTION);
        double[] reading = {1.0, 2.0, 3.0};
        sensor.setI(reading);
        mind.step();
        reading[0] = 9.0; // the body reuses its array
        sensor.setI(reading);
        mind.step();
        assertArrayEquals(new double[] {1.0, 2.0, 3.0}, c.getBuffer().get(1).value());
        assertArrayEquals(new double[] {9.0, 2.0, 3.0}, c.getBuffer().get(0).value());
        reading[1] = -5.0;
        assertArrayEquals(new double[] {9.0, 2.0, 3.0}, c.getBuffer().get(0).value());
    }

    @Test
    void aCustomCopierDeepCopiesOtherTypes() {
        Mind mind = Mind.stepped(100);
        MemoryObject sensor = mind.createMemoryObject("TEXT");
        SensorBufferCodelet<StringBuilder> c = new SensorBufferCodelet<>(sensor, mind.createMemoryObject("B"),
                StringBuilder.class, StringBuilder::new, 2);
        mind.insertCodelet(c, CyclePhase.PERCEPTION);
        StringBuilder text = new StringBuilder("ab");
        sensor.setI(text);
        mind.step();
        text.append("cd");
        assertEquals("ab", c.getBuffer().latest().value().toString());
    }

    @Test
    void storesNothingWhileTheSensorIsEmptyAndRejectsAnotherType() {
        Mind mind = Mind.stepped(100);
        MemoryObject sensor = mind.createMemoryObject("SONAR");
        SensorBufferCodelet<double[]> c = SensorBufferCodelet.ofRanges(sensor, mind.createMemoryObject("B"), 5);
        mind.insertCodelet(c, CyclePhase.PERCEPTION);
        mind.step();
        assertEquals(0, c.getBuffer().size());
        assertNull(c.getBuffer().latest());
        sensor.setI("not a reading");
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("SONAR"), e.getCause().getMessage());
        assertTrue(e.getCause().getMessage().contains("double[]"), e.getCause().getMessage());
    }

    @Test
    void capacityMustBePositiveAndClearEmpties() {
        assertThrows(IllegalArgumentException.class, () -> new SensorBuffer<double[]>(0));
        SensorBuffer<String> b = new SensorBuffer<>(2);
        b.add(new Snapshot<>("a", 1));
        b.add(new Snapshot<>("b", 2));
        b.add(new Snapshot<>("c", 3));
        assertEquals(List.of("b", "c"), b.toList().stream().map(Snapshot::value).toList());
        b.clear();
        assertEquals(0, b.size());
        b.add(new Snapshot<>("d", 4));
        assertEquals("d", b.get(0).value());
    }
}
