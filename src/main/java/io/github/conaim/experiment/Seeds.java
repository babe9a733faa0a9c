package io.github.conaim.experiment;

import io.github.conaim.learning.SplitMix64;
import java.nio.charset.StandardCharsets;

/**
 * Independent, reproducible seeds for every random stream of a run (start poses of each training
 * episode, test runs, the learner), derived from the run's seed. Because an episode's seed is a
 * function of the run seed and the episode number only, a resumed run draws exactly what a
 * straight run would.
 */
public final class Seeds {

    private Seeds() {
    }

    /**
     * @param seed   the run's seed
     * @param stream the stream's name, e.g. {@code "train"}
     * @param index  the index within the stream, e.g. the episode
     * @return a well-mixed seed for that stream and index
     */
    public static long derive(long seed, String stream, long index) {
        long h = 0xcbf29ce484222325L; // FNV-1a over the stream's name, then SplitMix64 finalisation
        for (byte b : stream.getBytes(StandardCharsets.UTF_8)) {
            h = (h ^ (b & 0xff)) * 0x100000001b3L;
        }
        SplitMix64 mix = new SplitMix64(seed ^ h);
        long a = mix.nextLong();
        return new SplitMix64(a ^ (index * 0x9e3779b97f4a7c15L)).nextLong();
    }
}
