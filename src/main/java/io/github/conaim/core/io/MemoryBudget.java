package io.github.conaim.core.io;

import java.util.Locale;

/**
 * The one place that checks a large allocation against the memory this JVM may use
 * ({@link Runtime#maxMemory()}) before making it, so that a value too large for the machine (a Q
 * table of 10^8 states, a 100000-pixel image, a list of two billion jobs) is refused with a message
 * naming the option and the size it would need, instead of an {@link OutOfMemoryError} later.
 */
public final class MemoryBudget {

    /** The share of the maximum heap one request may take: the rest is for everything else. */
    static final double SHARE = 0.75;

    private MemoryBudget() {
    }

    /** @return the bytes one request may take: {@value #SHARE} of {@link Runtime#maxMemory()} */
    public static long available() {
        return (long) (Runtime.getRuntime().maxMemory() * SHARE);
    }

    /**
     * Refuses an allocation that would not fit.
     *
     * @param what  names the option or field and its value, e.g. {@code --width 100000}
     * @param bytes the bytes it needs (saturate at {@link Long#MAX_VALUE} on overflow, see {@link #times})
     * @throws IllegalArgumentException {@code what: needs about N GiB, more than the M GiB this JVM may use ...}
     */
    public static void require(String what, long bytes) {
        require(what, bytes, available());
    }

    /** {@link #require(String, long)} against a given budget (for tests). */
    static void require(String what, long bytes, long budget) {
        if (bytes < 0 || bytes > budget) {
            throw new IllegalArgumentException(what + ": needs about " + size(bytes) + ", more than the " + size(budget)
                    + " this JVM may use for it (" + (int) (SHARE * 100) + "% of -Xmx; set a larger -Xmx in"
                    + " CONAIM_JAVA_OPTS, or ask for less)");
        }
    }

    /** @return {@code a × b × ...}, or {@link Long#MAX_VALUE} when the product overflows or a factor is negative */
    public static long times(long... factors) {
        long p = 1;
        for (long f : factors) {
            if (f < 0) {
                return Long.MAX_VALUE;
            }
            try {
                p = Math.multiplyExact(p, f);
            } catch (ArithmeticException e) {
                return Long.MAX_VALUE;
            }
        }
        return p;
    }

    /** @return a byte count for people: {@code 512 B}, {@code 3.2 MiB}, {@code 2.2 GiB}, {@code more than 8 EiB} */
    public static String size(long bytes) {
        if (bytes < 0 || bytes == Long.MAX_VALUE) {
            return "more than 8 EiB";
        }
        String[] units = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
        double v = bytes;
        int u = 0;
        while (v >= 1024 && u < units.length - 1) {
            v /= 1024;
            u++;
        }
        return u == 0 ? bytes + " B" : String.format(Locale.ROOT, "%.1f %s", v, units[u]);
    }
}
