package io.github.conaim.sensory.pioneer;

import java.util.Arrays;
import java.util.Objects;

/**
 * Parameters of the touch and hearing feature maps. Both maps have one value per
 * salience-map direction, the 8 front sonar headings by default, so they combine with F1 and F2.
 *
 * @param headingsDeg       the map's directions in the robot frame, degrees (default the sonars':
 *                          +90, +50, +30, +10, −10, −30, −50, −90)
 * @param touchTauMs        time constant of the touch map's recency weight {@code exp(−Δ/τ)}, ms (default 1000)
 * @param touchWindowMs     a contact older than this is forgotten, ms (default 2000)
 * @param hearingReference  the summed left + right intensity at which the hearing map saturates at
 *                          1, divided by 2 (default 0.25: a level-1 source 2 m from both microphones)
 */
public record TouchHearingFeatureParameters(double[] headingsDeg, double touchTauMs, double touchWindowMs,
        double hearingReference) {

    /** The defaults. */
    public static final TouchHearingFeatureParameters DEFAULTS = new TouchHearingFeatureParameters(
            new double[] {90, 50, 30, 10, -10, -30, -50, -90}, 1000, 2000, 0.25);

    /** @throws IllegalArgumentException naming the parameter out of range */
    public TouchHearingFeatureParameters {
        headingsDeg = Objects.requireNonNull(headingsDeg, "headingsDeg").clone();
        if (headingsDeg.length == 0) {
            throw new IllegalArgumentException("headingsDeg needs at least one direction");
        }
        if (!(touchTauMs > 0) || !(touchWindowMs >= 0) || !(hearingReference > 0) || !Double.isFinite(touchTauMs)
                || !Double.isFinite(touchWindowMs) || !Double.isFinite(hearingReference)) {
            throw new IllegalArgumentException("touchTauMs and hearingReference must be > 0 and touchWindowMs >= 0, got "
                    + touchTauMs + ", " + hearingReference + ", " + touchWindowMs);
        }
    }

    /** @return a copy of the directions, degrees */
    @Override
    public double[] headingsDeg() {
        return headingsDeg.clone();
    }

    /** @return the number of directions (the maps' dimension) */
    public int dimension() {
        return headingsDeg.length;
    }

    /**
     * @param deg a direction in the robot frame, degrees
     * @return the index of the nearest map direction (the lower index on a tie)
     */
    public int nearest(double deg) {
        int best = 0;
        double bestErr = Double.POSITIVE_INFINITY;
        for (int i = 0; i < headingsDeg.length; i++) {
            double e = Math.abs(deg - headingsDeg[i]);
            if (e < bestErr) {
                bestErr = e;
                best = i;
            }
        }
        return best;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TouchHearingFeatureParameters p && Arrays.equals(headingsDeg, p.headingsDeg)
                && touchTauMs == p.touchTauMs && touchWindowMs == p.touchWindowMs
                && hearingReference == p.hearingReference;
    }

    @Override
    public int hashCode() {
        return Objects.hash(Arrays.hashCode(headingsDeg), touchTauMs, touchWindowMs, hearingReference);
    }

    @Override
    public String toString() {
        return "TouchHearingFeatureParameters[headingsDeg=" + Arrays.toString(headingsDeg) + ", touchTauMs="
                + touchTauMs + ", touchWindowMs=" + touchWindowMs + ", hearingReference=" + hearingReference + "]";
    }
}
