package io.github.conaim.learning;

import java.util.random.RandomGenerator;

/**
 * SplitMix64 (Steele, Lea and Flood 2014; the generator inside {@link java.util.SplittableRandom}):
 * a small, fast generator whose whole state is one {@code long}.
 *
 * <p>Why not {@code SplittableRandom} or {@code Random}: neither exposes its state, and a run that
 * is checkpointed and resumed must continue with exactly the draws it would have made. Here
 * {@link #getState()} and {@link #setState(long)} are the checkpoint: save the long, restore it,
 * and the sequence continues bit for bit.
 *
 * <p>Not thread-safe: each run owns its generator.
 */
public final class SplitMix64 implements RandomGenerator {

    private static final long GOLDEN_GAMMA = 0x9E3779B97F4A7C15L;
    private static final double DOUBLE_UNIT = 0x1.0p-53;

    private long state;

    /** @param seed the initial state; every seed, 0 included, gives a good sequence */
    public SplitMix64(long seed) {
        this.state = seed;
    }

    /** @return the whole state of the generator: pass it to {@link #setState(long)} to resume */
    public long getState() {
        return state;
    }

    /** @param state a value from {@link #getState()}; the next draws continue from there */
    public void setState(long state) {
        this.state = state;
    }

    @Override
    public long nextLong() {
        long z = (state += GOLDEN_GAMMA);
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    @Override
    public int nextInt() {
        return (int) (nextLong() >>> 32);
    }

    /** @return a double uniform in [0, 1), from the top 53 bits of one draw */
    @Override
    public double nextDouble() {
        return (nextLong() >>> 11) * DOUBLE_UNIT;
    }

    /**
     * An unbiased integer in [0, bound), by Lemire's multiply-and-reject method (usually one
     * draw, no division).
     *
     * @throws IllegalArgumentException if {@code bound} is not positive
     */
    @Override
    public int nextInt(int bound) {
        if (bound <= 0) {
            throw new IllegalArgumentException("bound must be positive, got " + bound);
        }
        long m = (nextLong() >>> 32) * bound;
        long low = m & 0xFFFFFFFFL;
        if (low < bound) {
            long threshold = (0x1_0000_0000L - bound) % bound; // 2^32 mod bound
            while (low < threshold) {
                m = (nextLong() >>> 32) * bound;
                low = m & 0xFFFFFFFFL;
            }
        }
        return (int) (m >>> 32);
    }
}
