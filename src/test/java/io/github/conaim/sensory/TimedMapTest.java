package io.github.conaim.sensory;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TimedMapTest {

    @Test
    void constructorAndAccessorsCopyTheValues() {
        double[] v = {1, 2, 3};
        TimedMap m = new TimedMap(v, 42);
        v[0] = 99;
        assertEquals(1.0, m.get(0));
        double[] out = m.toArray();
        out[1] = 99;
        assertEquals(2.0, m.get(1));
        double[] into = new double[3];
        m.copyInto(into);
        assertArrayEquals(new double[] {1, 2, 3}, into);
        assertEquals(42L, m.getTimestamp());
        assertEquals(3, m.size());
    }

    @Test
    void argmaxTakesTheLowestIndexOnTiesAndIgnoresNaN() {
        assertEquals(1, new TimedMap(new double[] {0.2, 0.5, 0.1, 0.5}, 0).argmax());
        assertEquals(2, new TimedMap(new double[] {Double.NaN, -3, 7, Double.NaN}, 0).argmax());
        assertEquals(0, new TimedMap(new double[] {-1, -1, -1}, 0).argmax());
        assertEquals(0, new TimedMap(new double[] {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY}, 0).argmax());
        assertEquals(-1, new TimedMap(new double[] {Double.NaN}, 0).argmax());
        assertEquals(-1, new TimedMap(new double[0], 0).argmax());
        assertTrue(Double.isNaN(new TimedMap(new double[0], 0).max()));
        assertEquals(7.0, new TimedMap(new double[] {Double.NaN, -3, 7}, 0).max());
    }

    @Test
    void equalityIsByValuesAndTimestamp() {
        assertEquals(new TimedMap(new double[] {1, 2}, 5), new TimedMap(new double[] {1, 2}, 5));
        assertEquals(new TimedMap(new double[] {1, 2}, 5).hashCode(), new TimedMap(new double[] {1, 2}, 5).hashCode());
        assertNotEquals(new TimedMap(new double[] {1, 2}, 5), new TimedMap(new double[] {1, 2}, 6));
        assertNotEquals(new TimedMap(new double[] {1, 2}, 5), new TimedMap(new double[] {1, 3}, 5));
        assertArrayEquals(new double[] {0.5, 0.5}, TimedMap.filled(2, 0.5, 0).toArray());
    }
}
