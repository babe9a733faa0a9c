package io.github.conaim.cst.sensory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** CST's sensor buffer, as its source defines it, on a stepped mind. */
class CstSensorBufferCodeletTest {

    private static final class Rig {
        final Mind mind = Mind.stepped(100);
        final MemoryObject sensor = mind.createMemoryObject("SOURCE");
        final MemoryObject buffer = mind.createMemoryObject("DESTINATION", new ArrayList<>());
        final SensorBufferCodelet codelet = new SensorBufferCodelet("SOURCE", "DESTINATION", 2);

        Rig() {
            codelet.addInput(sensor);
            codelet.addOutput(buffer);
            mind.insertCodelet(codelet);
        }

        List<?> run(Object reading) {
            sensor.setI(reading);
            mind.step();
            return (List<?>) buffer.getI();
        }
    }

    private static String stepFails(Mind mind) {
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        return assertInstanceOf(IllegalStateException.class, e.getCause()).getMessage();
    }

    @Test
    void eachRunBuffersADeepCopyOfTheSensorMemoryObject() {
        Rig r = new Rig();
        r.sensor.setEvaluation(0.5);
        ArrayList<Integer> reading = new ArrayList<>(List.of(1, 2));
        r.sensor.setI(reading);
        long stamp = r.sensor.getTimestamp();
        r.mind.step();
        MemoryObject copy = (MemoryObject) ((List<?>) r.buffer.getI()).get(0);
        assertNotSame(r.sensor, copy);
        assertEquals("SOURCE", copy.getName());
        assertEquals(0.5, copy.getEvaluation());
        assertEquals(stamp, copy.getTimestamp());
        assertEquals(List.of(1, 2), copy.getI());
        reading.add(3); // the buffer keeps what the sensor held then
        assertEquals(List.of(1, 2), copy.getI());
    }

    @Test
    void theOldestCopyIsDroppedWhenTheBufferIsFull() {
        Rig r = new Rig();
        r.run(1);
        r.run(2);
        List<?> held = r.run(3);
        assertEquals(2, held.size());
        assertEquals(2, ((MemoryObject) held.get(0)).getI());
        assertEquals(3, ((MemoryObject) held.get(1)).getI());
    }

    @Test
    void asCstTheHeldListIsChangedInPlaceAndStrictPublishesANewOne() {
        Rig cst = new Rig();
        Object list = cst.buffer.getI();
        assertSame(list, cst.run(1));

        Rig strict = new Rig();
        strict.codelet.setStrict(true);
        List<?> first = (List<?>) strict.buffer.getI();
        List<?> after = strict.run(1);
        assertNotSame(first, after);
        assertTrue(first.isEmpty());
        assertEquals(1, after.size());
    }

    @Test
    void aBufferMemoryHoldingNothingGetsAList() {
        Rig r = new Rig();
        r.buffer.setI(null);
        assertEquals(1, r.run(7).size());
    }

    @Test
    void aMissingSensorMemoryIsNamed() {
        Mind mind = Mind.stepped(100);
        SensorBufferCodelet c = new SensorBufferCodelet("CAMERA", "BUFFER", 4);
        c.addOutput(mind.createMemoryObject("BUFFER", new ArrayList<>()));
        mind.insertCodelet(c);
        String m = stepFails(mind);
        assertTrue(m.contains("needs an input memory named 'CAMERA'"), m);
    }

    @Test
    void aReadingThatCannotBeCopiedIsNamed() {
        Rig r = new Rig();
        r.sensor.setI(new Object());
        String m = stepFails(r.mind);
        assertTrue(m.contains("sensor memory 'SOURCE' holds a java.lang.Object, which is not Serializable"), m);
    }

    @Test
    void aCapacityThatIsNotPositiveIsRejected() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new SensorBufferCodelet("S", "B", 0));
        assertTrue(e.getMessage().contains("capacity must be positive, got 0"), e.getMessage());
    }
}
