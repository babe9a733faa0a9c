package io.github.conaim.app.report;

import io.github.conaim.experiment.stats.Statistics;
import java.util.ArrayList;
import java.util.List;

/**
 * Statistics over the seeds of one configuration.
 *
 * <p>Two kinds are used. A number per seed (its test-phase mean action count, its mean reward in a
 * window) is summarised by {@link #estimate}: the mean and the <em>sample</em> standard deviation
 * (n − 1) across seeds, the spread one would expect between independent repetitions. Training curves
 * take {@link #seedWindows each seed's mean per window} of episodes ([w·size, (w+1)·size)) and draw
 * the mean of those across seeds with its 95% Student-t interval: the uncertainty of the mean
 * between independent repetitions, not the spread of the episodes within a window.
 */
public final class AcrossSeeds {

    /**
     * Mean and sample standard deviation of one number across seeds.
     *
     * @param n    seeds
     * @param mean their mean (NaN when n = 0)
     * @param sd   their sample standard deviation (NaN when n &lt; 2)
     */
    public record Estimate(int n, double mean, double sd) {
    }

    private AcrossSeeds() {
    }

    /** @return mean and sample standard deviation of {@code values} (NaNs excluded) */
    public static Estimate estimate(double[] values) {
        int n = 0;
        double sum = 0;
        for (double v : values) {
            if (!Double.isNaN(v)) {
                n++;
                sum += v;
            }
        }
        if (n == 0) {
            return new Estimate(0, Double.NaN, Double.NaN);
        }
        double mean = sum / n;
        if (n < 2) {
            return new Estimate(n, mean, Double.NaN);
        }
        double sq = 0;
        for (double v : values) {
            if (!Double.isNaN(v)) {
                sq += (v - mean) * (v - mean);
            }
        }
        return new Estimate(n, mean, Math.sqrt(sq / (n - 1)));
    }

    /**
     * One window of a training curve across seeds.
     *
     * @param first the window's first episode
     * @param end   one past its last episode in the longest series (where the curve draws it: the
     *              episodes done by then)
     * @param seeds each seed's mean over its episodes of the window, NaN for a seed without any
     * @param mean  the mean of the seeds' values
     * @param low   the lower end of the mean's 95% Student-t interval across those seeds, raised to
     *              the floor if below it; NaN with fewer than two seeds
     * @param high  its upper end, likewise
     * @param n     the seeds with episodes in the window
     */
    public record SeedWindow(int first, int end, double[] seeds, double mean, double low, double high, int n) {

        /** Copies the seeds' values. */
        public SeedWindow {
            seeds = seeds.clone();
        }

        /** @return each seed's mean over the window (a copy) */
        @Override
        public double[] seeds() {
            return seeds.clone();
        }
    }

    /**
     * Each seed's mean per window of {@code size} entries, and across the seeds their mean with its
     * 95% Student-t interval ({@link Statistics#meanCi}: t(0.975, n − 1) · s / √n over the n seeds'
     * values, not over the pooled episodes). Seeds may have different lengths: a window holds the
     * seeds that have entries in it. The interval is clamped at {@code floor} (0 for counts, which
     * cannot be negative; {@code Double.NEGATIVE_INFINITY} for none).
     *
     * @param series one series per seed (e.g. the reward of each training episode)
     * @param size   entries per window
     * @param floor  the least value the interval may reach
     * @return one window per {@code size} entries of the longest series
     * @throws IllegalArgumentException if {@code size} is not positive
     */
    public static List<SeedWindow> seedWindows(List<double[]> series, int size, double floor) {
        if (size <= 0) {
            throw new IllegalArgumentException("window size must be positive, got " + size);
        }
        int longest = 0;
        for (double[] s : series) {
            longest = Math.max(longest, s.length);
        }
        List<SeedWindow> out = new ArrayList<>();
        for (int start = 0; start < longest; start += size) {
            double[] perSeed = new double[series.size()];
            List<Double> present = new ArrayList<>();
            for (int k = 0; k < series.size(); k++) {
                double[] s = series.get(k);
                int to = Math.min(s.length, start + size);
                if (to <= start) {
                    perSeed[k] = Double.NaN;
                    continue;
                }
                double sum = 0;
                for (int i = start; i < to; i++) {
                    sum += s[i];
                }
                perSeed[k] = sum / (to - start);
                present.add(perSeed[k]);
            }
            Statistics.Estimate ci = Statistics.meanCi(present.stream().mapToDouble(Double::doubleValue).toArray());
            double low = Double.isNaN(ci.low()) ? Double.NaN : Math.max(floor, ci.low());
            double high = Double.isNaN(ci.high()) ? Double.NaN : Math.max(floor, ci.high());
            out.add(new SeedWindow(start, start + Math.min(size, longest - start), perSeed, ci.value(), low, high,
                    present.size()));
        }
        return out;
    }

    /**
     * The window size for curves of {@code episodes} episodes: the configured one, unless that gives
     * fewer than 5 windows (a short run), then about a tenth of the episodes.
     */
    public static int effectiveWindow(int configured, int episodes) {
        if (episodes <= 0 || configured <= 0) {
            return Math.max(1, configured);
        }
        int windows = (episodes + configured - 1) / configured;
        return windows >= 5 ? configured : Math.max(1, episodes / 10);
    }
}
