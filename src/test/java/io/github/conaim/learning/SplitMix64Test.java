package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class SplitMix64Test {

    /** SplittableRandom(seed) is SplitMix64 with the golden gamma: an independent reference. */
    @Test
    void longsMatchTheJdkSplittableRandomOfTheSameSeed() {
        for (long seed : new long[] {0L, 1L, -7L, 0x123456789ABCDEFL}) {
            SplitMix64 mine = new SplitMix64(seed);
            SplittableRandom jdk = new SplittableRandom(seed);
            for (int i = 0; i < 1000; i++) {
                assertEquals(jdk.nextLong(), mine.nextLong(), "seed " + seed + ", draw " + i);
            }
        }
    }

    @Test
    void savedStateResumesTheSequenceExactly() {
        SplitMix64 a = new SplitMix64(42);
        for (int i = 0; i < 17; i++) {
            a.nextDouble();
        }
        long saved = a.getState();
        long[] expected = new long[50];
        for (int i = 0; i < expected.length; i++) {
            expected[i] = a.nextLong();
        }
        SplitMix64 b = new SplitMix64(999);
        b.setState(saved);
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i], b.nextLong());
        }
    }

    @Test
    void doublesAreInTheUnitInterval() {
        SplitMix64 r = new SplitMix64(3);
        double sum = 0;
        int n = 100_000;
        for (int i = 0; i < n; i++) {
            double d = r.nextDouble();
            assertTrue(d >= 0.0 && d < 1.0, "draw " + d);
            sum += d;
        }
        // mean of U(0,1) is 1/2 with standard error sqrt(1/12/n) ≈ 0.0009
        assertEquals(0.5, sum / n, 0.005);
    }

    @Test
    void boundedIntsAreInRangeAndUniform() {
        SplitMix64 r = new SplitMix64(5);
        int bound = 3; // not a power of two: exercises the rejection step
        int n = 90_000;
        int[] counts = new int[bound];
        for (int i = 0; i < n; i++) {
            int k = r.nextInt(bound);
            assertTrue(k >= 0 && k < bound);
            counts[k]++;
        }
        double sigma = Math.sqrt(n * (1.0 / 3) * (2.0 / 3));
        for (int c : counts) {
            assertEquals(n / 3.0, c, 5 * sigma);
        }
        assertEquals(0, new SplitMix64(1).nextInt(1));
        assertThrows(IllegalArgumentException.class, () -> r.nextInt(0));
    }
}
