package io.github.conaim.app.report;

import io.github.conaim.experiment.stats.Statistics;
import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * 95% intervals that respect the bounds of what they describe, for the reports: a count (never
 * below 0) gets a percentile bootstrap of its mean, which stays within the values' own range; a
 * share of runs (between 0 and 1) gets the Wilson score interval. Both are deterministic (the
 * bootstrap is seeded), so a report is the same every time.
 */
final class Intervals {

    /** Bootstrap resamples. */
    static final int ROUNDS = 10_000;
    /** The bootstrap's seed. */
    static final long SEED = 1;
    /** How the reports name the count interval. */
    static final String BOOTSTRAP = "95% percentile-bootstrap interval (10 000 resamples of the seeds)";
    /** How the reports name the share interval. */
    static final String WILSON = "95% Wilson interval";

    private Intervals() {
    }

    /**
     * The mean of {@code x} with its 95% percentile-bootstrap interval; no interval (NaN ends) with
     * fewer than two values.
     */
    static Statistics.Estimate bootstrapMean(double[] x) {
        double m = Statistics.mean(x);
        if (x.length < 2) {
            return new Statistics.Estimate(m, Double.NaN, Double.NaN, x.length);
        }
        SplittableRandom r = new SplittableRandom(SEED);
        double[] means = new double[ROUNDS];
        for (int k = 0; k < ROUNDS; k++) {
            double s = 0;
            for (int i = 0; i < x.length; i++) {
                s += x[r.nextInt(x.length)];
            }
            means[k] = s / x.length;
        }
        Arrays.sort(means);
        return new Statistics.Estimate(m, means[(int) Math.floor(0.025 * (ROUNDS - 1))],
                means[(int) Math.ceil(0.975 * (ROUNDS - 1))], x.length);
    }

    /**
     * The share {@code k / n} with its 95% Wilson score interval, inside [0, 1]; NaN for n = 0.
     */
    static Statistics.Estimate wilson(int k, int n) {
        if (n <= 0) {
            return new Statistics.Estimate(Double.NaN, Double.NaN, Double.NaN, 0);
        }
        double z = 1.959963985;
        double p = (double) k / n;
        double z2 = z * z;
        double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
        double half = z * Math.sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
        return new Statistics.Estimate(p, Math.max(0, centre - half), Math.min(1, centre + half), n);
    }
}
