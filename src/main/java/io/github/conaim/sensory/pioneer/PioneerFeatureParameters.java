package io.github.conaim.sensory.pioneer;

import java.util.Arrays;
import java.util.Objects;

/**
 * The parameters of the Pioneer's feature maps (SPEC §3, §4), all with the SPEC's defaults.
 *
 * <p>The laser slices are given by their 0-based first rays; slice {@code k} runs from
 * {@code laserSliceStarts[k]} up to the next start (the last to {@code laserCount}), inclusive of
 * the first and exclusive of the end. The default {0, 22, 44, 66, 88, 110, 132, 154} over 180
 * rays is SPEC §4's 1-based [1,22], [23,44], ..., [133,154], [155,180]: seven slices of 22 rays
 * and a last of 26. There is one slice per sonar, so laser slice k looks where sonar k looks.
 *
 * @param sonarRangeM      the sonar's range, m: readings are normalised by it (SPEC: 1 m)
 * @param laserRangeM      the laser's range, m: readings are normalised by it (SPEC: 10 m = mr)
 * @param sonarCount       the number of sonars, also the dimension of F1 and F2 (SPEC: 8)
 * @param laserCount       the number of laser rays (SPEC: 180)
 * @param laserSliceStarts the 0-based first ray of each slice, one per sonar
 * @param directionScore   how F1 scores a direction
 * @param readings         how the maps read the sonar and the laser ({@link ReadingConvention#SPEC} by default)
 */
public record PioneerFeatureParameters(double sonarRangeM, double laserRangeM, int sonarCount, int laserCount,
        int[] laserSliceStarts, DirectionScore directionScore, ReadingConvention readings) {

    /** SPEC §3: sonar range, m. */
    public static final double DEFAULT_SONAR_RANGE_M = 1.0;
    /** SPEC §3: laser range, m (the thesis's mr). */
    public static final double DEFAULT_LASER_RANGE_M = 10.0;
    /** SPEC §3: front sonars. */
    public static final int DEFAULT_SONAR_COUNT = 8;
    /** SPEC §3: laser rays. */
    public static final int DEFAULT_LASER_COUNT = 180;
    /** SPEC §4: 0-based first ray of each laser slice. */
    private static final int[] DEFAULT_SLICE_STARTS = {0, 22, 44, 66, 88, 110, 132, 154};

    /** Every parameter at its SPEC default, direction scored by {@link DirectionScore#AGREEMENT}. */
    public static final PioneerFeatureParameters DEFAULTS = new PioneerFeatureParameters(DEFAULT_SONAR_RANGE_M,
            DEFAULT_LASER_RANGE_M, DEFAULT_SONAR_COUNT, DEFAULT_LASER_COUNT, DEFAULT_SLICE_STARTS,
            DirectionScore.AGREEMENT, ReadingConvention.SPEC);

    /** @throws IllegalArgumentException naming the parameter that is out of range */
    public PioneerFeatureParameters {
        Objects.requireNonNull(directionScore, "directionScore");
        Objects.requireNonNull(readings, "readings");
        Objects.requireNonNull(laserSliceStarts, "laserSliceStarts");
        if (!(sonarRangeM > 0) || !Double.isFinite(sonarRangeM)) {
            throw new IllegalArgumentException("sonarRangeM must be positive and finite, got " + sonarRangeM);
        }
        if (!(laserRangeM > 0) || !Double.isFinite(laserRangeM)) {
            throw new IllegalArgumentException("laserRangeM must be positive and finite, got " + laserRangeM);
        }
        if (sonarCount <= 0 || laserCount <= 0) {
            throw new IllegalArgumentException("sonarCount and laserCount must be positive, got "
                    + sonarCount + " and " + laserCount);
        }
        laserSliceStarts = laserSliceStarts.clone();
        if (laserSliceStarts.length != sonarCount) {
            throw new IllegalArgumentException("laserSliceStarts needs one slice per sonar (" + sonarCount
                    + "), got " + laserSliceStarts.length);
        }
        if (laserSliceStarts[0] != 0) {
            throw new IllegalArgumentException("the first laser slice must start at ray 0, got " + laserSliceStarts[0]);
        }
        for (int k = 1; k < laserSliceStarts.length; k++) {
            if (laserSliceStarts[k] <= laserSliceStarts[k - 1]) {
                throw new IllegalArgumentException("laserSliceStarts must increase, got " + Arrays.toString(laserSliceStarts));
            }
        }
        if (laserSliceStarts[laserSliceStarts.length - 1] >= laserCount) {
            throw new IllegalArgumentException("the last laser slice starts at " + laserSliceStarts[laserSliceStarts.length - 1]
                    + ", beyond the " + laserCount + " rays");
        }
    }

    /** The parameters with the SPEC's reading convention ({@link ReadingConvention#SPEC}). */
    public PioneerFeatureParameters(double sonarRangeM, double laserRangeM, int sonarCount, int laserCount,
            int[] laserSliceStarts, DirectionScore directionScore) {
        this(sonarRangeM, laserRangeM, sonarCount, laserCount, laserSliceStarts, directionScore, ReadingConvention.SPEC);
    }

    /** @return a copy of the 0-based first ray of each slice */
    @Override
    public int[] laserSliceStarts() {
        return laserSliceStarts.clone();
    }

    /**
     * @param k the slice, 0-based
     * @return the slice's first ray, 0-based inclusive
     */
    public int sliceStart(int k) {
        return laserSliceStarts[k];
    }

    /**
     * @param k the slice, 0-based
     * @return the ray after the slice's last, 0-based exclusive
     */
    public int sliceEnd(int k) {
        return k + 1 < laserSliceStarts.length ? laserSliceStarts[k + 1] : laserCount;
    }

    /**
     * @param score the direction score
     * @return these parameters with that score
     */
    public PioneerFeatureParameters withDirectionScore(DirectionScore score) {
        return new PioneerFeatureParameters(sonarRangeM, laserRangeM, sonarCount, laserCount, laserSliceStarts, score,
                readings);
    }

    /**
     * @param r how the maps read the sonar and the laser
     * @return these parameters with that convention
     */
    public PioneerFeatureParameters withReadings(ReadingConvention r) {
        return new PioneerFeatureParameters(sonarRangeM, laserRangeM, sonarCount, laserCount, laserSliceStarts,
                directionScore, r);
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof PioneerFeatureParameters)) {
            return false;
        }
        PioneerFeatureParameters p = (PioneerFeatureParameters) o;
        return Double.compare(sonarRangeM, p.sonarRangeM) == 0 && Double.compare(laserRangeM, p.laserRangeM) == 0
                && sonarCount == p.sonarCount && laserCount == p.laserCount
                && Arrays.equals(laserSliceStarts, p.laserSliceStarts) && directionScore == p.directionScore
                && readings.equals(p.readings);
    }

    @Override
    public int hashCode() {
        int h = Objects.hash(sonarRangeM, laserRangeM, sonarCount, laserCount, Arrays.hashCode(laserSliceStarts),
                directionScore);
        return readings.equals(ReadingConvention.SPEC) ? h : 31 * h + readings.hashCode();
    }

    @Override
    public String toString() {
        return "PioneerFeatureParameters[sonarRangeM=" + sonarRangeM + ", laserRangeM=" + laserRangeM
                + ", sonarCount=" + sonarCount + ", laserCount=" + laserCount + ", laserSliceStarts="
                + Arrays.toString(laserSliceStarts) + ", directionScore=" + directionScore
                + (readings.equals(ReadingConvention.SPEC) ? "" : ", readings=" + readings) + "]";
    }
}
