package io.github.conaim.experiment.study;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import java.util.Locale;

/**
 * The size of a sweep design, counted in {@code long} from its declaration before any setting is
 * made, so that a design too large to run (or whose count would overflow) is refused with the
 * estimate rather than expanded until memory runs out or wrapped to zero settings.
 */
final class DesignSize {

    /** The most runs (settings × test variants × configurations × seeds, twins included) a sweep may have. */
    static final long MAX_RUNS = 100_000;

    private DesignSize() {
    }

    /** @return {@code a × b}, or {@link Long#MAX_VALUE} when it overflows */
    static long times(long a, long b) {
        try {
            return Math.multiplyExact(a, b);
        } catch (ArithmeticException e) {
            return Long.MAX_VALUE;
        }
    }

    /** @return the settings of a full design of {@code factors}: the product of their level counts */
    static long full(List<SweepDesign.Factor> factors) {
        long n = 1;
        for (SweepDesign.Factor f : factors) {
            n = times(n, f.levels().size());
        }
        return n;
    }

    /**
     * @return the settings the design declares: the full product, 2 to the number of base factors
     *         of a fractional design, or the listed rows
     */
    static long settings(JsonNode design, List<SweepDesign.Factor> factors) {
        String type = design.path("type").asText("full");
        return switch (type) {
            case "fractional" -> {
                int generated = design.path("generators").isObject() ? design.get("generators").size() : 0;
                int base = Math.max(0, factors.size() - generated);
                yield base >= 63 ? Long.MAX_VALUE : 1L << base;
            }
            case "list" -> design.path("settings").isArray() ? design.get("settings").size() : 0;
            default -> full(factors);
        };
    }

    /**
     * Refuses a design with more than {@value #MAX_RUNS} runs.
     *
     * @throws IllegalArgumentException naming the source and giving the estimate
     */
    static void require(String source, JsonNode design, List<SweepDesign.Factor> factors,
            List<SweepDesign.Factor> testFactors, int configurations, int seeds, boolean twins) {
        long settings = settings(design, factors);
        long tests = full(testFactors);
        long runs = times(times(times(settings, tests), configurations), seeds);
        runs = twins ? times(runs, 2) : runs;
        if (runs > MAX_RUNS) {
            throw new IllegalArgumentException(source + ": the design has " + count(settings) + " settings x "
                    + count(tests) + " test variants x " + configurations + " configurations x " + seeds + " seeds"
                    + (twins ? " x 2 (untrained twins)" : "") + " = " + count(runs) + " runs, more than the " + MAX_RUNS
                    + " a sweep may have; use a fractional or listed design, or fewer factors or seeds");
        }
    }

    private static String count(long n) {
        return n == Long.MAX_VALUE ? "more than 9.2e18" : n < 1_000_000_000 ? Long.toString(n)
                : String.format(Locale.ROOT, "%.2g", (double) n);
    }
}
