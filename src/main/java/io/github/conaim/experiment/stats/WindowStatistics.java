package io.github.conaim.experiment.stats;

import java.util.ArrayList;
import java.util.List;

/**
 * Mean and standard deviation of a series per window of consecutive entries: the thesis plots
 * rewards and action counts as mean ± std per window of episodes (Figs. 7.7–7.14).
 */
public final class WindowStatistics {

    /**
     * One window.
     *
     * @param first index of the window's first entry
     * @param count how many entries it holds
     * @param mean  their mean
     * @param std   their population standard deviation
     */
    public record Window(int first, int count, double mean, double std) {
    }

    private WindowStatistics() {
    }

    /**
     * Splits {@code values} into windows of {@code size}; the last may be shorter.
     *
     * @throws IllegalArgumentException if {@code size} is not positive
     */
    public static List<Window> of(double[] values, int size) {
        if (size <= 0) {
            throw new IllegalArgumentException("window size must be positive, got " + size);
        }
        List<Window> out = new ArrayList<>();
        for (int start = 0; start < values.length; start += size) {
            int end = Math.min(values.length, start + size);
            out.add(window(values, start, end));
        }
        return out;
    }

    /** @return mean and std of {@code values[from, to)} */
    public static Window window(double[] values, int from, int to) {
        int n = to - from;
        if (n <= 0) {
            return new Window(from, 0, Double.NaN, Double.NaN);
        }
        double sum = 0;
        for (int i = from; i < to; i++) {
            sum += values[i];
        }
        double mean = sum / n;
        double sq = 0;
        for (int i = from; i < to; i++) {
            double d = values[i] - mean;
            sq += d * d;
        }
        return new Window(from, n, mean, Math.sqrt(sq / n));
    }

    /** @return mean and population std of all of {@code values} */
    public static Window all(double[] values) {
        return window(values, 0, values.length);
    }
}
