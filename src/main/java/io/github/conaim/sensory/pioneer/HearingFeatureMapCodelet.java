package io.github.conaim.sensory.pioneer;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.FeatureMapCodelet;
import java.util.List;
import java.util.Objects;

/**
 * The hearing feature map: where the sound comes from, as loud as it is. From the
 * left and right microphone intensities I_L, I_R (total {@code I = I_L + I_R}):
 *
 * <pre>
 *   r = (I_L − I_R) / I            ∈ [−1, 1], the normalised left/right difference
 *   φ = 90° · r                    the estimated bearing (+ left)
 *   a = min(1, I / (2 · I_ref))    the loudness
 *   f[nearest direction to φ] = a, every other value 0
 * </pre>
 *
 * and all zeros in silence (I = 0). A pair of microphones cannot tell front from back, so a source
 * behind is heard in front at the mirrored bearing; the linear φ(r) under-estimates lateral
 * bearings (e.g. a level-1 source 1 m to the left with the default body shadow gives r ≈ 0.62,
 * φ ≈ 56°), so orienting takes successive turns. Input: a memory holding {@code double[2]}.
 */
public class HearingFeatureMapCodelet extends FeatureMapCodelet {

    private final Memory microphones;
    private final TouchHearingFeatureParameters params;

    /**
     * @param microphones the memory holding {left, right} intensities
     * @param featureMap  the memory receiving the map
     * @param params      the maps' parameters
     */
    public HearingFeatureMapCodelet(Memory microphones, MemoryObject featureMap, TouchHearingFeatureParameters params) {
        super(List.of(microphones), featureMap, params.dimension());
        this.microphones = Objects.requireNonNull(microphones, "microphones");
        this.params = params;
        setName("HearingFeatureMap");
    }

    /**
     * Computes the map.
     *
     * @param left   left intensity, ≥ 0
     * @param right  right intensity, ≥ 0
     * @param params the parameters
     * @param out    receives the map, of {@code params.dimension()} values
     */
    public static void compute(double left, double right, TouchHearingFeatureParameters params, double[] out) {
        java.util.Arrays.fill(out, 0.0);
        double total = left + right;
        if (!(total > 0)) {
            return;
        }
        double r = (left - right) / total;
        double phi = 90.0 * r;
        out[params.nearest(phi)] = Math.min(1.0, total / (2 * params.hearingReference()));
    }

    @Override
    protected boolean computeFeatures(double[] out) {
        Object info = microphones.getI();
        if (info == null) {
            return false;
        }
        if (!(info instanceof double[] m) || m.length != 2) {
            throw new IllegalStateException("memory '" + microphones.getName() + "' must hold double[2] {left, right}, got "
                    + (info instanceof double[] d ? "double[" + d.length + "]" : info.getClass().getName()));
        }
        compute(m[0], m[1], params, out);
        return true;
    }
}
