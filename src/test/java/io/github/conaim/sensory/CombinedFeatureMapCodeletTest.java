package io.github.conaim.sensory;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.List;
import org.junit.jupiter.api.Test;

class CombinedFeatureMapCodeletTest {

    private final Mind mind = Mind.stepped(100);
    private final MemoryObject f1 = mind.createMemoryObject("F1");
    private final MemoryObject f2 = mind.createMemoryObject("F2");
    private final MemoryObject weights = mind.createMemoryObject("WEIGHTS");
    private final MemoryObject combined = mind.createMemoryObject("COMBINED");

    CombinedFeatureMapCodeletTest() {
        mind.insertCodelet(new WeightedCombinedFeatureMapCodelet(List.of(f1, f2), weights, combined, 3),
                CyclePhase.ATTENTION);
    }

    @Test
    void defaultWeightsAreOneSoCIsTheSum() {
        assertArrayEquals(new double[] {1.0, 1.0}, WeightedCombinedFeatureMapCodelet.defaultWeights(2));
        f1.setI(new TimedMap(new double[] {0.25, 0.5, 0.0}, 0));
        f2.setI(new TimedMap(new double[] {0.125, 0.0, 1.0}, 0));
        mind.step();
        TimedMap c = (TimedMap) combined.getI();
        assertArrayEquals(new double[] {0.375, 0.5, 1.0}, c.toArray(), 1e-15);
        assertEquals(0L, c.getTimestamp());
    }

    @Test
    void weightsAreReadFromTheWeightsMemoryEveryCycle() {
        f1.setI(new TimedMap(new double[] {0.25, 0.5, 0.0}, 0));
        f2.setI(new TimedMap(new double[] {0.125, 0.0, 1.0}, 0));
        weights.setI(new double[] {2.0, 0.5});
        mind.step();
        // C = 2·F1 + 0.5·F2 = (0.5 + 0.0625, 1.0 + 0, 0 + 0.5)
        assertArrayEquals(new double[] {0.5625, 1.0, 0.5}, ((TimedMap) combined.getI()).toArray(), 1e-15);
        weights.setI(new double[] {0.0, 1.0});
        mind.step();
        assertArrayEquals(new double[] {0.125, 0.0, 1.0}, ((TimedMap) combined.getI()).toArray(), 1e-15);
        assertEquals(100L, ((TimedMap) combined.getI()).getTimestamp());
    }

    @Test
    void writesNothingUntilEveryFeatureMapIsThere() {
        f1.setI(new TimedMap(new double[] {1, 1, 1}, 0));
        mind.step();
        assertNull(combined.getI());
    }

    @Test
    void wrongWeightCountOrDimensionFailsNamingTheMemory() {
        f1.setI(new TimedMap(new double[] {1, 1, 1}, 0));
        f2.setI(new TimedMap(new double[] {1, 1, 1}, 0));
        weights.setI(new double[] {1.0});
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("'WEIGHTS' has 1 weights for 2 feature maps"),
                e.getCause().getMessage());
        weights.setI(null);
        f2.setI(new TimedMap(new double[] {1, 1}, 0));
        e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("'F2' has dimension 2"), e.getCause().getMessage());
    }
}
