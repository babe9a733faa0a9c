package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class SeedsTest {

    /**
     * The derivation written out from its definition (FNV-1a 64 over the stream's UTF-8 bytes, then
     * SplitMix64), with the JDK's SplittableRandom as SplitMix64: its first nextLong() from seed s is
     * SplitMix64's first output from state s.
     */
    private static long reference(long seed, String stream, long index) {
        long h = 0xcbf29ce484222325L;
        for (byte b : stream.getBytes(StandardCharsets.UTF_8)) {
            h ^= b & 0xff;
            h *= 0x100000001b3L;
        }
        long a = new SplittableRandom(seed ^ h).nextLong();
        return new SplittableRandom(a ^ (index * 0x9e3779b97f4a7c15L)).nextLong();
    }

    @Test
    void valuesFollowTheDefinitionSoTheyNeverChangeUnnoticed() {
        // a change here would make resumed runs and stored results disagree with new ones
        for (long seed : new long[] {0, 1, 5, -1, Long.MAX_VALUE}) {
            for (String stream : List.of("train", "test", "learner", "é")) {
                for (long k : new long[] {0, 1, 999, 1L << 40}) {
                    assertEquals(reference(seed, stream, k), Seeds.derive(seed, stream, k),
                            seed + "/" + stream + "/" + k);
                }
            }
        }
    }

    @Test
    void streamsIndicesAndSeedsGiveDistinctSeeds() {
        Set<Long> all = new HashSet<>();
        int n = 0;
        for (long seed = 1; seed <= 5; seed++) {
            for (String stream : List.of("train", "test", "learner")) {
                for (int k = 0; k < 1000; k++) {
                    all.add(Seeds.derive(seed, stream, k));
                    n++;
                }
            }
        }
        assertEquals(n, all.size());
        // the pair (seed, index) is not symmetric
        assertNotEquals(Seeds.derive(1, "train", 2), Seeds.derive(2, "train", 1));
    }

    @Test
    void derivedSeedsLookRandom() {
        // over 3000 derived seeds each bit is set about half of the time: 1500 ± 5σ (σ = 27.4)
        int[] ones = new int[64];
        for (String stream : List.of("train", "test", "learner")) {
            for (int k = 0; k < 1000; k++) {
                long v = Seeds.derive(1, stream, k);
                for (int b = 0; b < 64; b++) {
                    ones[b] += (int) ((v >>> b) & 1);
                }
            }
        }
        for (int b = 0; b < 64; b++) {
            assertEquals(1500, ones[b], 137, "bit " + b);
        }
    }
}
