package io.github.conaim.sim.scene;

/**
 * When a stimulus is on, in simulated milliseconds since the episode's reset: first onset at
 * {@code startMs}, on for {@code durationMs}, repeated every {@code periodMs} (0: once), at most
 * {@code count} onsets (0: no limit).
 *
 * @param startMs    first onset, ms, ≥ 0
 * @param durationMs how long each occurrence lasts, ms, &gt; 0
 * @param periodMs   time between onsets, ms; 0 for a single occurrence, else ≥ durationMs
 * @param count      the number of onsets, 0 for unlimited
 */
public record Schedule(long startMs, long durationMs, long periodMs, int count) {

    /** @throws IllegalArgumentException if a value is out of range */
    public Schedule {
        if (startMs < 0 || durationMs <= 0 || periodMs < 0 || count < 0) {
            throw new IllegalArgumentException("schedule needs startMs >= 0, durationMs > 0, periodMs >= 0, count >= 0;"
                    + " got " + startMs + ", " + durationMs + ", " + periodMs + ", " + count);
        }
        if (periodMs > 0 && periodMs < durationMs) {
            throw new IllegalArgumentException("periodMs " + periodMs + " is shorter than durationMs " + durationMs);
        }
    }

    /**
     * @param timeMs simulated time, ms
     * @return the index of the occurrence running at {@code timeMs} (onset ≤ t &lt; onset + duration), or −1
     */
    public long occurrenceAt(long timeMs) {
        long k = onsetIndexAtOrBefore(timeMs);
        if (k < 0) {
            return -1;
        }
        return timeMs - onset(k) < durationMs ? k : -1;
    }

    /** @return whether an occurrence is running at {@code timeMs} */
    public boolean isOn(long timeMs) {
        return occurrenceAt(timeMs) >= 0;
    }

    /** @return the onset of occurrence {@code k}, ms */
    public long onset(long k) {
        return startMs + k * periodMs;
    }

    /** @return the last occurrence whose onset is at or before {@code timeMs}, or −1 */
    public long onsetIndexAtOrBefore(long timeMs) {
        if (timeMs < startMs) {
            return -1;
        }
        long k = periodMs == 0 ? 0 : (timeMs - startMs) / periodMs;
        if (count > 0) {
            k = Math.min(k, count - 1);
        }
        return k;
    }
}
