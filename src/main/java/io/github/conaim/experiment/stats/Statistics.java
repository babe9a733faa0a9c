package io.github.conaim.experiment.stats;

import java.util.Arrays;

/**
 * The statistics the reports use: means with Student-t 95% intervals, Welch intervals of a
 * difference, the one-sided Mann–Whitney U test, the one-sided Wilcoxon signed-rank test of paired
 * samples, medians and quantiles, and seeded bootstrap intervals of a median and of a ratio of means. Pure functions over arrays; NaN values are refused, not skipped.
 */
public final class Statistics {

    private Statistics() {
    }

    /**
     * A mean (or difference) with its 95% interval.
     *
     * @param value the estimate
     * @param low   the interval's lower end (NaN with fewer than two values)
     * @param high  its upper end
     * @param n     the values it rests on
     */
    public record Estimate(double value, double low, double high, int n) {

        /** @return half the interval's width, NaN when there is none */
        public double halfWidth() {
            return (high - low) / 2;
        }
    }

    /** @return the arithmetic mean; NaN for no values */
    public static double mean(double[] x) {
        check(x);
        double s = 0;
        for (double v : x) {
            s += v;
        }
        return x.length == 0 ? Double.NaN : s / x.length;
    }

    /** @return the sample standard deviation (n − 1); NaN for fewer than two values */
    public static double sd(double[] x) {
        if (x.length < 2) {
            return Double.NaN;
        }
        double m = mean(x);
        double s = 0;
        for (double v : x) {
            s += (v - m) * (v - m);
        }
        return Math.sqrt(s / (x.length - 1));
    }

    /** @return the median; NaN for no values */
    public static double median(double[] x) {
        check(x);
        if (x.length == 0) {
            return Double.NaN;
        }
        double[] s = x.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }

    /** @return the mean with its Student-t 95% interval */
    public static Estimate meanCi(double[] x) {
        double m = mean(x);
        if (x.length < 2) {
            return new Estimate(m, Double.NaN, Double.NaN, x.length);
        }
        double h = t975(x.length - 1) * sd(x) / Math.sqrt(x.length);
        return new Estimate(m, m - h, m + h, x.length);
    }

    /** @return mean(a) − mean(b) with its Welch 95% interval */
    public static Estimate differenceCi(double[] a, double[] b) {
        double d = mean(a) - mean(b);
        if (a.length < 2 || b.length < 2) {
            return new Estimate(d, Double.NaN, Double.NaN, a.length + b.length);
        }
        double va = sd(a) * sd(a) / a.length;
        double vb = sd(b) * sd(b) / b.length;
        double se = Math.sqrt(va + vb);
        if (se == 0) {
            return new Estimate(d, d, d, a.length + b.length);
        }
        double df = (va + vb) * (va + vb) / (va * va / (a.length - 1) + vb * vb / (b.length - 1));
        double h = t975(df) * se;
        return new Estimate(d, d - h, d + h, a.length + b.length);
    }

    /** t(0.975) for 1..30 degrees of freedom, from the standard tables. */
    private static final double[] T975 = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622,
        2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687,
        2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};

    /**
     * The 0.975 quantile of Student's t with {@code df} degrees of freedom: the table for whole df up
     * to 30 (linear between them), the Cornish–Fisher series beyond (error below 1e-4 there).
     */
    public static double t975(double df) {
        if (!(df >= 1)) {
            throw new IllegalArgumentException("degrees of freedom must be at least 1, got " + df);
        }
        if (df <= 30) {
            int lo = (int) Math.floor(df);
            if (lo == 30) {
                return T975[29];
            }
            double f = df - lo;
            return T975[lo - 1] * (1 - f) + T975[lo] * f;
        }
        double z = 1.959963985;
        double g1 = (z * z * z + z) / 4;
        double g2 = (5 * Math.pow(z, 5) + 16 * z * z * z + 3 * z) / 96;
        double g3 = (3 * Math.pow(z, 7) + 19 * Math.pow(z, 5) + 17 * z * z * z - 15 * z) / 384;
        double g4 = (79 * Math.pow(z, 9) + 776 * Math.pow(z, 7) + 1482 * Math.pow(z, 5) - 1920 * z * z * z - 945 * z)
                / 92160;
        return z + g1 / df + g2 / (df * df) + g3 / (df * df * df) + g4 / (df * df * df * df);
    }

    /**
     * The one-sided Mann–Whitney U test that {@code a} tends to exceed {@code b}: the normal
     * approximation with the tie correction and a continuity correction.
     *
     * @return the p value of "a is not stochastically greater than b"; 1 when every value ties
     */
    public static double mannWhitneyGreater(double[] a, double[] b) {
        check(a);
        check(b);
        int n1 = a.length;
        int n2 = b.length;
        if (n1 == 0 || n2 == 0) {
            return Double.NaN;
        }
        double[] all = new double[n1 + n2];
        System.arraycopy(a, 0, all, 0, n1);
        System.arraycopy(b, 0, all, n1, n2);
        Integer[] order = new Integer[all.length];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (i, j) -> Double.compare(all[i], all[j]));
        double[] rank = new double[all.length];
        double tieTerm = 0;
        for (int i = 0; i < order.length;) {
            int j = i;
            while (j + 1 < order.length && all[order[j + 1]] == all[order[i]]) {
                j++;
            }
            double r = (i + j) / 2.0 + 1;
            for (int k = i; k <= j; k++) {
                rank[order[k]] = r;
            }
            double t = j - i + 1;
            tieTerm += t * t * t - t;
            i = j + 1;
        }
        double r1 = 0;
        for (int i = 0; i < n1; i++) {
            r1 += rank[i];
        }
        double u = r1 - n1 * (n1 + 1) / 2.0;
        double n = n1 + n2;
        double mu = n1 * n2 / 2.0;
        double var = n1 * n2 / 12.0 * ((n + 1) - tieTerm / (n * (n - 1)));
        if (var <= 0) {
            return 1.0;
        }
        double zz = (u - mu - 0.5) / Math.sqrt(var);
        return 1 - phi(zz);
    }

    /** The standard normal distribution function (Abramowitz–Stegun 7.1.26 through erf, |error| &lt; 1.5e-7). */
    public static double phi(double z) {
        double x = Math.abs(z) / Math.sqrt(2);
        double t = 1 / (1 + 0.3275911 * x);
        double erf = 1 - (((((1.061405429 * t - 1.453152027) * t) + 1.421413741) * t - 0.284496736) * t + 0.254829592)
                * t * Math.exp(-x * x);
        return z >= 0 ? (1 + erf) / 2 : (1 - erf) / 2;
    }

    /**
     * mean(a) / mean(b) with a 95% percentile bootstrap interval (both samples resampled), seeded.
     *
     * @param rounds bootstrap rounds, positive
     * @param seed   the resampling seed
     */
    public static Estimate ratioOfMeansCi(double[] a, double[] b, int rounds, long seed) {
        double ratio = mean(a) / mean(b);
        if (a.length < 2 || b.length < 2) {
            return new Estimate(ratio, Double.NaN, Double.NaN, a.length + b.length);
        }
        java.util.SplittableRandom r = new java.util.SplittableRandom(seed);
        double[] rs = new double[rounds];
        for (int k = 0; k < rounds; k++) {
            double sa = 0;
            double sb = 0;
            for (int i = 0; i < a.length; i++) {
                sa += a[r.nextInt(a.length)];
            }
            for (int i = 0; i < b.length; i++) {
                sb += b[r.nextInt(b.length)];
            }
            rs[k] = (sa / a.length) / (sb / b.length);
        }
        Arrays.sort(rs);
        return new Estimate(ratio, rs[(int) Math.floor(0.025 * (rounds - 1))], rs[(int) Math.ceil(0.975 * (rounds - 1))],
                a.length + b.length);
    }

    /**
     * The p-quantile by linear interpolation between order statistics (type 7, as R's default):
     * position (n − 1)·p of the sorted values.
     *
     * @param p in [0, 1]
     * @return the quantile; NaN for no values
     */
    public static double quantile(double[] x, double p) {
        check(x);
        if (!(p >= 0 && p <= 1)) {
            throw new IllegalArgumentException("a quantile's p must be in [0, 1], got " + p);
        }
        if (x.length == 0) {
            return Double.NaN;
        }
        double[] s = x.clone();
        Arrays.sort(s);
        double h = (s.length - 1) * p;
        int lo = (int) Math.floor(h);
        int hi = Math.min(lo + 1, s.length - 1);
        return s[lo] + (h - lo) * (s[hi] - s[lo]);
    }

    /**
     * The median with a 95% percentile bootstrap interval (the values resampled with replacement),
     * seeded: over units such as seeds.
     *
     * @param rounds bootstrap rounds, positive
     * @param seed   the resampling seed
     */
    public static Estimate medianCi(double[] x, int rounds, long seed) {
        double m = median(x);
        if (rounds <= 0) {
            throw new IllegalArgumentException("bootstrap rounds must be positive, got " + rounds);
        }
        if (x.length < 2) {
            return new Estimate(m, Double.NaN, Double.NaN, x.length);
        }
        java.util.SplittableRandom r = new java.util.SplittableRandom(seed);
        double[] ms = new double[rounds];
        double[] b = new double[x.length];
        for (int k = 0; k < rounds; k++) {
            for (int i = 0; i < x.length; i++) {
                b[i] = x[r.nextInt(x.length)];
            }
            ms[k] = median(b);
        }
        Arrays.sort(ms);
        return new Estimate(m, ms[(int) Math.floor(0.025 * (rounds - 1))], ms[(int) Math.ceil(0.975 * (rounds - 1))],
                x.length);
    }

    /**
     * The one-sided Wilcoxon signed-rank test of paired samples, {@code a} above {@code b}: the
     * differences a_i − b_i, zeros dropped, ranked by absolute value (ties share the mean rank);
     * W+ is the sum of the ranks of the positive differences, and the p value is
     * P(W+ ≥ observed) under the null that each rank's sign is a fair coin, computed exactly
     * by counting the 2^n sign patterns (with the ties' mean ranks). 1 when no difference is
     * non-zero.
     *
     * @param a the first of each pair
     * @param b the second, as long as {@code a}
     * @return the exact one-sided p value
     */
    public static double wilcoxonSignedRankGreater(double[] a, double[] b) {
        check(a);
        check(b);
        if (a.length != b.length) {
            throw new IllegalArgumentException("paired samples of different lengths: " + a.length + " and " + b.length);
        }
        double[] d = new double[a.length];
        int n = 0;
        for (int i = 0; i < a.length; i++) {
            double v = a[i] - b[i];
            if (v != 0) {
                d[n++] = v;
            }
        }
        if (n == 0) {
            return 1.0;
        }
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) {
            order[i] = i;
        }
        double[] dd = Arrays.copyOf(d, n);
        Arrays.sort(order, (i, j) -> Double.compare(Math.abs(dd[i]), Math.abs(dd[j])));
        int[] twiceRank = new int[n];
        for (int i = 0; i < n;) {
            int j = i;
            while (j + 1 < n && Math.abs(dd[order[j + 1]]) == Math.abs(dd[order[i]])) {
                j++;
            }
            int twice = (i + 1) + (j + 1); // twice the mean of ranks i+1 .. j+1
            for (int k = i; k <= j; k++) {
                twiceRank[order[k]] = twice;
            }
            i = j + 1;
        }
        int observed = 0;
        int total = 0;
        for (int i = 0; i < n; i++) {
            total += twiceRank[i];
            if (dd[i] > 0) {
                observed += twiceRank[i];
            }
        }
        double[] ways = new double[total + 1];
        ways[0] = 1;
        for (int i = 0; i < n; i++) {
            for (int s = total; s >= twiceRank[i]; s--) {
                ways[s] += ways[s - twiceRank[i]];
            }
        }
        double above = 0;
        double all = 0;
        for (int s = 0; s <= total; s++) {
            all += ways[s];
            if (s >= observed) {
                above += ways[s];
            }
        }
        return above / all;
    }

    private static void check(double[] x) {
        for (double v : x) {
            if (Double.isNaN(v)) {
                throw new IllegalArgumentException("a NaN value among " + Arrays.toString(x));
            }
        }
    }
}
