package io.github.conaim.sensory;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.List;
import java.util.Objects;

/**
 * CONAIM's combined feature map (thesis §3.2.1, §6.1, "CombinedFeatureMap Codelet"): merges the
 * feature maps F_1..F_K, all of the same dimension, into one map C. Abstract because the way to
 * combine depends on the application's data (§6.1.1);
 * {@link WeightedCombinedFeatureMapCodelet} is the weighted sum of the thesis.
 *
 * <p>A run in which some feature map memory is still empty writes nothing.
 */
public abstract class CombinedFeatureMapCodelet extends BoundCodelet {

    private final Memory[] featureMaps;
    private final TimedMap[] current;
    private final MemoryObject combined;
    private final double[] scratch;

    /**
     * @param featureMaps the memories holding the feature maps, each a {@link TimedMap}
     * @param combined    the memory that receives C
     * @param dimension   the dimension of every map, positive
     */
    protected CombinedFeatureMapCodelet(List<? extends Memory> featureMaps, MemoryObject combined, int dimension) {
        if (featureMaps.isEmpty()) {
            throw new IllegalArgumentException("a combined feature map needs at least one feature map");
        }
        if (dimension <= 0) {
            throw new IllegalArgumentException("map dimension must be positive, got " + dimension);
        }
        this.featureMaps = featureMaps.toArray(new Memory[0]);
        this.current = new TimedMap[this.featureMaps.length];
        this.combined = Objects.requireNonNull(combined, "combined");
        this.scratch = new double[dimension];
        for (Memory m : this.featureMaps) {
            addInput(m);
        }
        addOutput(combined);
    }

    /**
     * Combines the feature maps.
     *
     * @param maps the current feature maps, in the constructor's order, each of the output's
     *             dimension; do not keep the array
     * @param out  the combined map to fill
     */
    protected abstract void combine(TimedMap[] maps, double[] out);

    @Override
    public void proc() {
        for (int k = 0; k < featureMaps.length; k++) {
            Object info = featureMaps[k].getI();
            if (info == null) {
                return;
            }
            if (!(info instanceof TimedMap)) {
                throw new IllegalStateException("feature map memory '" + featureMaps[k].getName() + "' holds a "
                        + info.getClass().getTypeName() + ", expected a TimedMap");
            }
            TimedMap m = (TimedMap) info;
            if (m.size() != scratch.length) {
                throw new IllegalStateException("feature map '" + featureMaps[k].getName() + "' has dimension "
                        + m.size() + ", the combined map " + scratch.length);
            }
            current[k] = m;
        }
        combine(current, scratch);
        combined.setI(new TimedMap(scratch, getMindClock().millis()));
    }

    /** @return the number of feature maps combined */
    public int getFeatureMapCount() {
        return featureMaps.length;
    }

    /** @return the combined map's dimension */
    public int getDimension() {
        return scratch.length;
    }

    /** @return the memory that receives C */
    public MemoryObject getCombinedMemory() {
        return combined;
    }
}
