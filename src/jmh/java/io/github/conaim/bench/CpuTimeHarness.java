package io.github.conaim.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.Locale;

/**
 * The JMH-free harness of the cycle benchmarks: rounds of a fixed number of cycles, each timed by
 * the thread's CPU clock (a load-robust figure on a shared machine). Prints every round.
 */
final class CpuTimeHarness {

    private CpuTimeHarness() {
    }

    /** One cycle of the code measured. */
    @FunctionalInterface
    interface Cycle {
        void run();
    }

    /** The rounds' rates: the median, the least and the greatest, in cycles per CPU-second. */
    record Rates(double median, double min, double max) {
    }

    /**
     * @param rounds   rounds measured
     * @param perRound cycles per round
     * @param warmup   rounds run first and not counted
     * @param cycle    the cycle
     * @return the measured rounds' rates
     */
    static Rates measure(int rounds, int perRound, int warmup, Cycle cycle) {
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        if (!threads.isCurrentThreadCpuTimeSupported()) {
            throw new IllegalStateException("this JVM cannot measure thread CPU time");
        }
        double[] rates = new double[rounds];
        for (int r = -warmup; r < rounds; r++) {
            long cpu0 = threads.getCurrentThreadCpuTime();
            long wall0 = System.nanoTime();
            for (int i = 0; i < perRound; i++) {
                cycle.run();
            }
            long cpu = threads.getCurrentThreadCpuTime() - cpu0;
            long wall = System.nanoTime() - wall0;
            double rate = perRound / (cpu / 1e9);
            System.out.printf(Locale.ROOT, "%s %d: %.0f cycles/cpu-s, %.0f cycles/wall-s%n",
                    r < 0 ? "warm-up" : "round", r < 0 ? r + warmup : r, rate, perRound / (wall / 1e9));
            if (r >= 0) {
                rates[r] = rate;
            }
        }
        double[] sorted = rates.clone();
        Arrays.sort(sorted);
        double median = rounds % 2 == 1 ? sorted[rounds / 2] : (sorted[rounds / 2 - 1] + sorted[rounds / 2]) / 2;
        return new Rates(median, sorted[0], sorted[rounds - 1]);
    }
}
