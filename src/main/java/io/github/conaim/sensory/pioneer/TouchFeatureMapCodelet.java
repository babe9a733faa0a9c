package io.github.conaim.sensory.pioneer;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.robot.BumperReading;
import io.github.conaim.sensory.FeatureMapCodelet;
import java.util.List;
import java.util.Objects;

/**
 * The touch feature map: which direction of the body was touched, weighted by how
 * recently. For each bumper segment k with a last contact at {@code t_k} and
 * {@code Δ = now − t_k ≤ window} (now = the reading's time):
 *
 * <pre>  f[n(k)] = max(f[n(k)], exp(−Δ / τ))</pre>
 *
 * where n(k) is the map direction nearest to the segment's centre bearing clamped to [−90°, +90°]:
 * the map has the 8 front directions of the salience map, so a touch on the rear half counts on
 * the side it is on (±90°). Every other value is 0, and all are 0 before any contact.
 *
 * <p>Input: a memory holding a {@link BumperReading}; the segment bearings are given once.
 */
public class TouchFeatureMapCodelet extends FeatureMapCodelet {

    private final Memory bumper;
    private final int[] direction;
    private final TouchHearingFeatureParameters params;

    /**
     * @param bumper          the memory holding the bumper reading
     * @param featureMap      the memory receiving the map
     * @param segmentBearings each bumper segment's centre bearing, rad, in the robot frame
     * @param params          the maps' parameters
     */
    public TouchFeatureMapCodelet(Memory bumper, MemoryObject featureMap, double[] segmentBearings,
            TouchHearingFeatureParameters params) {
        super(List.of(bumper), featureMap, params.dimension());
        this.bumper = Objects.requireNonNull(bumper, "bumper");
        this.params = params;
        setName("TouchFeatureMap");
        direction = new int[segmentBearings.length];
        for (int k = 0; k < segmentBearings.length; k++) {
            direction[k] = directionOf(segmentBearings[k], params);
        }
    }

    /**
     * @param bearing a body bearing, rad
     * @param params  the maps' parameters
     * @return the map direction a touch at that bearing counts on
     */
    public static int directionOf(double bearing, TouchHearingFeatureParameters params) {
        double deg = Math.toDegrees(Math.IEEEremainder(bearing, 2 * Math.PI));
        return params.nearest(Math.max(-90.0, Math.min(90.0, deg)));
    }

    @Override
    protected boolean computeFeatures(double[] out) {
        Object info = bumper.getI();
        if (info == null) {
            return false;
        }
        if (!(info instanceof BumperReading r)) {
            throw new IllegalStateException("memory '" + bumper.getName() + "' holds a " + info.getClass().getName()
                    + ", expected a BumperReading");
        }
        if (r.segments() != direction.length) {
            throw new IllegalStateException("bumper reading has " + r.segments() + " segments, the map was built for "
                    + direction.length);
        }
        java.util.Arrays.fill(out, 0.0);
        for (int k = 0; k < direction.length; k++) {
            long last = r.lastContactMs(k);
            if (last == BumperReading.NEVER) {
                continue;
            }
            double age = r.timeMs() - last;
            if (age < 0 || age > params.touchWindowMs()) {
                continue;
            }
            double w = Math.exp(-age / params.touchTauMs());
            out[direction[k]] = Math.max(out[direction[k]], w);
        }
        return true;
    }
}
