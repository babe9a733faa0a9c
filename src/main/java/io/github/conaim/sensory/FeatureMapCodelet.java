package io.github.conaim.sensory;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.List;
import java.util.Objects;

/**
 * CONAIM's feature map extractor (thesis §6.1, Fig. 6.2, "FeatureMap Codelet"): reads sensory
 * memory and writes one feature map F_k, a {@link TimedMap} of fixed dimension, into its output
 * memory. Abstract because each application chooses its own features (§6.1.1); a subclass
 * implements {@link #computeFeatures(double[])}.
 *
 * <p>The output array handed to {@code computeFeatures} is reused from run to run; the map
 * written to memory is a copy, so readers never see a half-computed map.
 */
public abstract class FeatureMapCodelet extends BoundCodelet {

    private final MemoryObject featureMap;
    private final double[] scratch;

    /**
     * @param inputs     the memories the features are computed from (usually sensor buffers)
     * @param featureMap the memory that receives the map
     * @param dimension  the map's dimension, positive
     */
    protected FeatureMapCodelet(List<? extends Memory> inputs, MemoryObject featureMap, int dimension) {
        if (dimension <= 0) {
            throw new IllegalArgumentException("feature map dimension must be positive, got " + dimension);
        }
        this.featureMap = Objects.requireNonNull(featureMap, "featureMap");
        this.scratch = new double[dimension];
        for (Memory m : inputs) {
            addInput(m);
        }
        addOutput(featureMap);
    }

    /**
     * Computes the feature map from the inputs.
     *
     * @param out the map to fill, of {@link #getDimension()} elements; holds the previous run's
     *            values on entry
     * @return true to publish {@code out}, false when the inputs hold nothing yet
     */
    protected abstract boolean computeFeatures(double[] out);

    @Override
    public void proc() {
        if (computeFeatures(scratch)) {
            featureMap.setI(new TimedMap(scratch, getMindClock().millis()));
        }
    }

    /** @return the feature map's dimension */
    public int getDimension() {
        return scratch.length;
    }

    /** @return the memory that receives the map */
    public MemoryObject getFeatureMapMemory() {
        return featureMap;
    }
}
