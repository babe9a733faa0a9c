package io.github.conaim.sensory;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.List;
import org.junit.jupiter.api.Test;

/** An application defines its own feature by extending FeatureMapCodelet (thesis §6.1.1). */
class FeatureMapCodeletTest {

    /** Proximity: 1 − reading, from the newest buffered snapshot. */
    static final class ProximityFeature extends FeatureMapCodelet {
        private final Memory buffer;

        ProximityFeature(Memory buffer, MemoryObject out) {
            super(List.of(buffer), out, 2);
            this.buffer = buffer;
        }

        @Override
        protected boolean computeFeatures(double[] out) {
            Snapshot<?> s = ((SensorBuffer<?>) buffer.getI()).latest();
            if (s == null) {
                return false;
            }
            double[] v = (double[]) s.value();
            out[0] = 1 - v[0];
            out[1] = 1 - v[1];
            return true;
        }
    }

    @Test
    void anApplicationFeatureRunsAfterTheBufferAndPublishesATimedMap() {
        Mind mind = Mind.stepped(100);
        MemoryObject sensor = mind.createMemoryObject("S");
        MemoryObject buffer = mind.createMemoryObject("S_BUFFER");
        MemoryObject feature = mind.createMemoryObject("PROXIMITY");
        ProximityFeature f = new ProximityFeature(buffer, feature);
        // same phase: insertion order puts the buffer first
        mind.insertCodelet(SensorBufferCodelet.ofRanges(sensor, buffer, 4), CyclePhase.PERCEPTION);
        mind.insertCodelet(f, CyclePhase.PERCEPTION);
        mind.step();
        assertNull(feature.getI()); // nothing sensed yet
        sensor.setI(new double[] {0.25, 1.0});
        mind.step();
        TimedMap m = (TimedMap) feature.getI();
        assertArrayEquals(new double[] {0.75, 0.0}, m.toArray());
        assertEquals(100L, m.getTimestamp());
        assertEquals(2, f.getDimension());
    }
}
