package io.github.conaim.sensory.pioneer;

import java.util.Arrays;
import java.util.Objects;

/**
 * The Pioneer's two feature maps (thesis §6.4, SPEC §4) as plain functions over arrays, shared by
 * {@link DirectionFeatureMapCodelet} and {@link DistanceFeatureMapCodelet} and testable on their
 * own. An instance holds scratch arrays, so the per-cycle path does not allocate; it is not
 * thread-safe (one per codelet).
 *
 * <h2>Normalisation</h2>
 * Readings are in metres. Each is normalised by its sensor's range, {@code ô = min(max(o, 0), R) / R}
 * (sonar R = 1 m, laser R = mr = 10 m), so that ô ∈ [0, 1]; a reading beyond the range saturates
 * at 1, as the sensor itself would report it.
 *
 * <h2>F1, direction (eqs. 6.1–6.4)</h2>
 * {@code tf[n] = sign(ô[n](t) − ô[n](t−1))} for each sonar and each laser ray;
 * {@code z[n] = score(count(tf[n]), N)}, where count is how many of the N sensors of that kind
 * have the same sign as sensor n and score is the {@link DirectionScore};
 * {@code f1[k] = max(z1[k], max over laser slice k of z2)}. With no reading at t−1 (the first
 * cycle) F1 is all zeros. Normalising does not change a sign; it is done so that F1 and F2 see
 * the same observations.
 *
 * <h2>F2, distance (eq. 6.5)</h2>
 * Eq. 6.5 reads {@code f2[n] = |o2[n] − mean(o2)| / mr} with o2 in metres and mr = 10 m; §6.5
 * says the laser readings are "only normalized before the computation of distance". Both describe
 * one and the same division by mr: we normalise once, {@code f2[n] = |ô2[n] − mean(ô2)|}
 * (equal to {@code |o2[n] − mean(o2)| / mr} in metres), and do not divide by mr a second time,
 * which would squeeze F2 into [0, 0.1] and make it negligible beside F1 ∈ [0, 1] in the combined
 * map. So f2 ∈ [0, 1). The 180 values are reduced to one per sonar by the max over each laser
 * slice (SPEC §4 [resolution]).
 *
 * <h2>Reading conventions</h2>
 * With a {@link ReadingConvention} other than {@link ReadingConvention#SPEC} the laser's readings
 * are rounded and/or reversed before both maps, and under {@link ReadingConvention.SonarNoDetection#ZERO}
 * a sonar's sign in F1 is 0 unless both its readings detect something (are below the sonar's range).
 */
public final class PioneerFeatures {

    private final PioneerFeatureParameters p;
    private final int[] sonarSigns;
    private final int[] laserSigns;
    private final int[] counts = new int[3]; // index sign + 1
    private final double[] bySign = new double[3];
    /** Normalised readings at t and t−1, reused from call to call (the largest sensor's length). */
    private final double[] nowScratch;
    private final double[] prevScratch;
    /** The laser's readings at t and t−1 under a convention other than the SPEC's (null under the SPEC's). */
    private final double[] laserNowScratch;
    private final double[] laserPrevScratch;

    /** @param parameters the feature parameters */
    public PioneerFeatures(PioneerFeatureParameters parameters) {
        this.p = Objects.requireNonNull(parameters, "parameters");
        this.sonarSigns = new int[p.sonarCount()];
        this.laserSigns = new int[p.laserCount()];
        int n = Math.max(p.sonarCount(), p.laserCount());
        this.nowScratch = new double[n];
        this.prevScratch = new double[n];
        boolean asMeasured = p.readings().laserAsMeasured();
        this.laserNowScratch = asMeasured ? null : new double[p.laserCount()];
        this.laserPrevScratch = asMeasured ? null : new double[p.laserCount()];
    }

    /**
     * @param reading a range reading, m
     * @param range   the sensor's range, m
     * @return the reading normalised to [0, 1], saturating beyond the range
     */
    public static double normalise(double reading, double range) {
        return Math.min(Math.max(reading, 0.0), range) / range;
    }

    /**
     * Eq. 6.1.
     *
     * @param delta a reading's change between t−1 and t
     * @return 1 if it grew (the object recedes), −1 if it shrank (approaches), 0 otherwise
     */
    public static int sign(double delta) {
        return delta > 0 ? 1 : delta < 0 ? -1 : 0;
    }

    /**
     * F1, the direction feature map (eqs. 6.1–6.4).
     *
     * @param sonarPrev the sonar readings at t−1, m, or null when there is none
     * @param sonarNow  the sonar readings at t, m
     * @param laserPrev the laser readings at t−1, m, or null when there is none
     * @param laserNow  the laser readings at t, m
     * @param out       receives the {@code sonarCount} values of F1
     */
    public void direction(double[] sonarPrev, double[] sonarNow, double[] laserPrev, double[] laserNow, double[] out) {
        checkLength("sonar", sonarNow, p.sonarCount());
        checkLength("laser", laserNow, p.laserCount());
        checkLength("F1", out, p.sonarCount());
        Arrays.fill(out, 0.0);
        DirectionScore score = p.directionScore();
        if (sonarPrev != null) {
            checkLength("previous sonar", sonarPrev, p.sonarCount());
            signs(sonarPrev, sonarNow, p.sonarRangeM(), sonarSigns,
                    p.readings().sonar() == ReadingConvention.SonarNoDetection.ZERO);
            int n = sonarSigns.length;
            for (int k = 0; k < out.length; k++) {
                out[k] = score.score(counts[sonarSigns[k] + 1], n);
            }
        }
        if (laserPrev != null) {
            checkLength("previous laser", laserPrev, p.laserCount());
            if (laserNowScratch != null) {
                laserNow = p.readings().laser(laserNow, laserNowScratch);
                laserPrev = p.readings().laser(laserPrev, laserPrevScratch);
            }
            signs(laserPrev, laserNow, p.laserRangeM(), laserSigns, false);
            int n = laserSigns.length;
            // every ray of one sign scores the same, so a slice's max is the best score among the signs present
            for (int s = 0; s < 3; s++) {
                bySign[s] = counts[s] > 0 ? score.score(counts[s], n) : 0.0; // a sign no ray has is never read
            }
            for (int k = 0; k < out.length; k++) {
                double m = out[k];
                for (int i = p.sliceStart(k), end = p.sliceEnd(k); i < end; i++) {
                    double z = bySign[laserSigns[i] + 1];
                    if (z > m) {
                        m = z;
                    }
                }
                out[k] = m;
            }
        }
    }

    /**
     * Fills {@code signs} with eq. 6.1 over normalised readings and {@link #counts} with the tallies;
     * with {@code bothDetect} a sensor whose reading at t or t−1 is at or beyond the range is 0.
     */
    private void signs(double[] prev, double[] now, double range, int[] signs, boolean bothDetect) {
        int n = signs.length;
        double[] a = normaliseAll(now, range, n, nowScratch);
        double[] b = normaliseAll(prev, range, n, prevScratch);
        int down = 0;
        int up = 0;
        for (int i = 0; i < n; i++) {
            int s = bothDetect && !(now[i] < range && prev[i] < range) ? 0 : sign(a[i] - b[i]);
            signs[i] = s;
            down += s < 0 ? 1 : 0;
            up += s > 0 ? 1 : 0;
        }
        counts[0] = down;
        counts[1] = n - down - up;
        counts[2] = up;
    }

    /** @return {@code out}, its first n values the readings normalised by {@link #normalise} */
    private static double[] normaliseAll(double[] readings, double range, int n, double[] out) {
        for (int i = 0; i < n; i++) {
            out[i] = Math.min(Math.max(readings[i], 0.0), range) / range;
        }
        return out;
    }

    /**
     * F2, the distance feature map (eq. 6.5 reduced by slices): {@code f2[k] = max over slice k of
     * |ô2[i] − mean(ô2)|}.
     *
     * @param laserNow the laser readings at t, m
     * @param out      receives the {@code sonarCount} values of F2
     */
    public void distance(double[] laserNow, double[] out) {
        checkLength("laser", laserNow, p.laserCount());
        checkLength("F2", out, p.sonarCount());
        if (laserNowScratch != null) {
            laserNow = p.readings().laser(laserNow, laserNowScratch);
        }
        double range = p.laserRangeM();
        double[] norm = normaliseAll(laserNow, range, laserNow.length, nowScratch);
        double sum = 0.0;
        for (int i = 0; i < laserNow.length; i++) {
            sum += norm[i];
        }
        double mean = sum / laserNow.length;
        for (int k = 0; k < out.length; k++) {
            double m = 0.0;
            for (int i = p.sliceStart(k), end = p.sliceEnd(k); i < end; i++) {
                double f = Math.abs(norm[i] - mean);
                if (f > m) {
                    m = f;
                }
            }
            out[k] = m;
        }
    }

    /** @return the parameters */
    public PioneerFeatureParameters getParameters() {
        return p;
    }

    private static void checkLength(String what, double[] a, int expected) {
        if (a.length != expected) {
            throw new IllegalArgumentException(what + " has " + a.length + " values, expected " + expected);
        }
    }
}
