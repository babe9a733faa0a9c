package io.github.conaim.sensory.pioneer;

import java.util.Objects;

/**
 * How the feature maps read the sonar and the laser before F1 and F2: the SPEC's plain readings,
 * or the conventions of the group's application code (docs/resolutions.md, "What the thesis's code
 * did"). Readings reach the maps in metres, a sonar with nothing in range reading its range and the
 * laser's rays ordered leftmost first.
 *
 * @param sonar         what a sonar with nothing in range means to F1
 * @param laserRounding whether the laser's readings are rounded before the maps
 * @param laserOrder    the order of the laser's readings
 */
public record ReadingConvention(SonarNoDetection sonar, LaserRounding laserRounding, LaserOrder laserOrder) {

    /** The SPEC's readings: the sonar's range, the laser unrounded and leftmost first. */
    public static final ReadingConvention SPEC = new ReadingConvention(SonarNoDetection.RANGE, LaserRounding.NONE,
            LaserOrder.AS_SCANNED);

    /** What F1 makes of a sonar with nothing in range. */
    public enum SonarNoDetection {
        /**
         * The reading is the range (1 m, normalised 1): a change to or from nothing in range is a change
         * of direction like any other. SPEC §3.
         */
        RANGE,
        /**
         * The reading is 0, and a sonar's change of direction counts only when both readings detect
         * something: otherwise it is "unchanged". The group's code (its sonar reader writes 0 when
         * nothing is detected; its F1 tests both detection flags). The learner's sonar state reads
         * the 0 too ({@link ReadingConvention#sonar}), so "nothing in range" reads like "touching".
         */
        ZERO
    }

    /**
     * The sonar's readings as a state reads them.
     *
     * @param readings the readings, m; nothing in range reads {@code range} or more
     * @param range    the sonar's range, m
     * @param out      receives them: under {@link SonarNoDetection#ZERO} 0 where nothing is in range
     * @return {@code out}
     */
    public double[] sonar(double[] readings, double range, double[] out) {
        for (int i = 0; i < readings.length; i++) {
            out[i] = sonar == SonarNoDetection.ZERO && !(readings[i] < range) ? 0.0 : readings[i];
        }
        return out;
    }

    /** Whether the laser's readings are rounded. */
    public enum LaserRounding {
        /** As measured. SPEC §3. */
        NONE,
        /**
         * To 0.01 m ({@code Math.round(r · 100) / 100}), so a ray's change under half a centimetre
         * reads "unchanged" in F1. The group's code.
         */
        CENTIMETRE;

        /** @return the reading as this rounding leaves it, m */
        public double apply(double reading) {
            return this == NONE ? reading : Math.round(reading * 100.0) / 100.0;
        }
    }

    /** The order of the laser's readings in the maps. */
    public enum LaserOrder {
        /** Leftmost ray first, as the body scans (ray i at 90° − (i + ½)·180°/N), aligned with sonar 0. */
        AS_SCANNED,
        /** Rightmost first: the reverse, so laser slice k looks where sonar 7 − k looks. */
        REVERSED
    }

    /** @throws NullPointerException naming the missing part */
    public ReadingConvention {
        Objects.requireNonNull(sonar, "sonar");
        Objects.requireNonNull(laserRounding, "laserRounding");
        Objects.requireNonNull(laserOrder, "laserOrder");
    }

    /** @return whether the laser's readings reach the maps as measured */
    public boolean laserAsMeasured() {
        return laserRounding == LaserRounding.NONE && laserOrder == LaserOrder.AS_SCANNED;
    }

    /**
     * The laser's readings as the maps read them.
     *
     * @param readings the readings, m, leftmost first
     * @param out      receives them rounded and ordered; may not be {@code readings}
     * @return {@code out}
     */
    public double[] laser(double[] readings, double[] out) {
        int n = readings.length;
        for (int i = 0; i < n; i++) {
            double r = laserRounding.apply(readings[i]);
            out[laserOrder == LaserOrder.REVERSED ? n - 1 - i : i] = r;
        }
        return out;
    }

    /** @return this convention with another sonar rule */
    public ReadingConvention withSonar(SonarNoDetection s) {
        return new ReadingConvention(s, laserRounding, laserOrder);
    }

    /** @return this convention with another laser rounding */
    public ReadingConvention withLaserRounding(LaserRounding r) {
        return new ReadingConvention(sonar, r, laserOrder);
    }

    /** @return this convention with another laser order */
    public ReadingConvention withLaserOrder(LaserOrder o) {
        return new ReadingConvention(sonar, laserRounding, o);
    }
}
