package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import io.github.conaim.experiment.WindowStatistics;
import java.util.ArrayList;
import java.util.List;

/**
 * Statistics over the seeds of one configuration.
 *
 * <p>Two kinds are used. A number per seed (its test-phase mean action count, its mean reward in a
 * window) is summarised by {@link #estimate}: the mean and the <em>sample</em> standard deviation
 * (n − 1) across seeds, the spread one would expect between independent repetitions. Training curves
 * are {@link #pooledWindows pooled}: window w holds the episodes [w·size, (w+1)·size) of every seed,
 * and its mean ± (population) std is taken over all of them, so with one seed the curve is exactly
 * the thesis's mean ± std per window of episodes (Figs. 7.7–7.14), and with several the band also
 * holds the spread between seeds.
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
     * Pools the seeds' series per window of {@code size} entries; seeds may have different lengths
     * (a window holds what each seed has of it).
     *
     * @param series one series per seed (e.g. the reward of each training episode)
     * @return one window per {@code size} entries of the longest series
     * @throws IllegalArgumentException if {@code size} is not positive
     */
    public static List<WindowStatistics.Window> pooledWindows(List<double[]> series, int size) {
        if (size <= 0) {
            throw new IllegalArgumentException("window size must be positive, got " + size);
        }
        int longest = 0;
        for (double[] s : series) {
            longest = Math.max(longest, s.length);
        }
        List<WindowStatistics.Window> out = new ArrayList<>();
        for (int start = 0; start < longest; start += size) {
            List<Double> pool = new ArrayList<>();
            for (double[] s : series) {
                for (int i = start; i < Math.min(s.length, start + size); i++) {
                    pool.add(s[i]);
                }
            }
            double[] values = new double[pool.size()];
            for (int i = 0; i < values.length; i++) {
                values[i] = pool.get(i);
            }
            WindowStatistics.Window w = WindowStatistics.all(values);
            out.add(new WindowStatistics.Window(start, w.count(), w.mean(), w.std()));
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
