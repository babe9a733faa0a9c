package io.github.conaim.sensory;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * The combined feature map of the thesis: {@code C[n] = Σ_k w_k F_k[n]} (SPEC §5, thesis §6.1
 * "weighted sum ... considering the weights presented in WeightMO"). The weights are read every
 * run from a weights memory object holding a {@code double[]} of one weight per feature map, so
 * a top-down process may change them while the mind runs. An empty (null) weights memory means
 * every weight is {@value #DEFAULT_WEIGHT} (§7.3: "all have the same importance").
 */
public class WeightedCombinedFeatureMapCodelet extends CombinedFeatureMapCodelet {

    /** SPEC §5: the weight of every feature map by default. */
    public static final double DEFAULT_WEIGHT = 1.0;

    private final Memory weights;

    /**
     * @param featureMaps the memories holding F_1..F_K
     * @param weights     the weights memory, holding a {@code double[K]} or null
     * @param combined    the memory that receives C
     * @param dimension   the maps' dimension
     */
    public WeightedCombinedFeatureMapCodelet(List<? extends Memory> featureMaps, Memory weights,
            MemoryObject combined, int dimension) {
        super(featureMaps, combined, dimension);
        this.weights = Objects.requireNonNull(weights, "weights");
        setName("CombinedFeatureMap");
        addInput(weights);
    }

    /**
     * @param count the number of feature maps
     * @return {@code count} weights of {@value #DEFAULT_WEIGHT}
     */
    public static double[] defaultWeights(int count) {
        double[] w = new double[count];
        Arrays.fill(w, DEFAULT_WEIGHT);
        return w;
    }

    @Override
    protected void combine(TimedMap[] maps, double[] out) {
        Object info = weights.getI();
        double[] w = null;
        if (info != null) {
            if (!(info instanceof double[])) {
                throw new IllegalStateException("weights memory '" + weights.getName() + "' holds a "
                        + info.getClass().getTypeName() + ", expected double[]");
            }
            w = (double[]) info;
            if (w.length != maps.length) {
                throw new IllegalStateException("weights memory '" + weights.getName() + "' has " + w.length
                        + " weights for " + maps.length + " feature maps");
            }
        }
        Arrays.fill(out, 0.0);
        for (int k = 0; k < maps.length; k++) {
            double wk = w == null ? DEFAULT_WEIGHT : w[k];
            TimedMap f = maps[k];
            for (int n = 0; n < out.length; n++) {
                out[n] += wk * f.get(n);
            }
        }
    }

    /** @return the weights memory */
    public Memory getWeightsMemory() {
        return weights;
    }
}
