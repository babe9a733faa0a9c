package io.github.conaim.cst.attention;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * CST 1.6's combined feature map codelet ({@code br.unicamp.cst.attention.CombFeatMapCodelet}),
 * on this library's core: the base of a combined map, a weighted sum of feature maps (bottom-up
 * and top-down). {@link CFM} is CST's implementation.
 *
 * <p>As CST: the inputs are the feature maps first, in the order of {@link #feat_maps_names},
 * then the weights memory, last; the outputs are the memories named {@value #COMB_FM} (the
 * combined map) and {@value #TYPE} (which kind of map won at each element).
 */
public abstract class CombFeatMapCodelet extends Codelet {

    /** The name of the combined map's output memory. */
    public static final String COMB_FM = "COMB_FM";
    /** The name of the winners' type output memory. */
    public static final String TYPE = "TYPE";

    /** The combined map's output memory; null when there is none. */
    protected MemoryObject comb_feature_mapMO;
    /** The feature map memories, in the order of {@link #feat_maps_names}. */
    protected List<MemoryObject> feature_maps;
    /** The feature maps' names. */
    protected CopyOnWriteArrayList<String> feat_maps_names;
    /** The weights memory: one weight per feature map. */
    protected Memory weights;
    /** The time window, the size of a buffer. */
    protected int timeWindow;
    /** The dimension of the combined map. */
    protected int CFMdimension;
    /** The winners' type output memory; null when there is none. */
    protected MemoryObject winnersType;

    /**
     * @param featmapsnames the feature maps' names
     * @param timeWin       the time window, the size of a buffer
     * @param CFMdim        the dimension of the combined map
     */
    protected CombFeatMapCodelet(CopyOnWriteArrayList<String> featmapsnames, int timeWin, int CFMdim) {
        feature_maps = new CopyOnWriteArrayList<>();
        feat_maps_names = featmapsnames;
        timeWindow = timeWin;
        CFMdimension = CFMdim;
    }

    /**
     * Binds the inputs: the first {@code feat_maps_names.size()} are the feature maps, the last
     * is the weights; and the outputs {@value #COMB_FM} and {@value #TYPE} (null when missing).
     * The list {@link #feature_maps} is refilled (CST's grows by the feature maps at every run).
     *
     * @throws IllegalStateException when there are not enough inputs, or a feature map input is
     *                               not a memory object
     */
    @Override
    public void accessMemoryObjects() {
        int k = feat_maps_names == null ? 0 : feat_maps_names.size();
        List<Memory> in = getInputs();
        int size = in == null ? 0 : in.size();
        if (size < k + 1) {
            throw new IllegalStateException(getClass().getSimpleName() + " '" + getName() + "' needs " + k
                    + " feature map inputs and the weights memory last, " + (k + 1) + " inputs; it has " + size);
        }
        List<MemoryObject> maps = new java.util.ArrayList<>(k);
        for (int i = 0; i < k; i++) {
            Memory m = in.get(i);
            if (!(m instanceof MemoryObject)) {
                throw new IllegalStateException(getClass().getSimpleName() + " '" + getName() + "': input #" + i + " ('"
                        + m.getName() + "', feature map '" + feat_maps_names.get(i) + "') must be a MemoryObject");
            }
            maps.add((MemoryObject) m);
        }
        if (!sameMemories(maps, feature_maps)) {
            feature_maps.clear();
            feature_maps.addAll(maps);
        }
        weights = in.get(size - 1);
        comb_feature_mapMO = output(COMB_FM);
        winnersType = output(TYPE);
    }

    /** Identity, not MemoryObject's value equality: another memory with the same value is another input. */
    private static boolean sameMemories(List<MemoryObject> a, List<MemoryObject> b) {
        if (a.size() != b.size()) {
            return false;
        }
        for (int i = 0; i < a.size(); i++) {
            if (a.get(i) != b.get(i)) {
                return false;
            }
        }
        return true;
    }

    private MemoryObject output(String name) {
        Memory m = getOutput(name);
        return m instanceof MemoryObject ? (MemoryObject) m : null;
    }

    @Override
    public void calculateActivation() {
        // CST does not use the activation here
    }

    /** Computes and publishes the combined map. */
    public abstract void calculateCombFeatMap();

    /** Runs {@link #calculateCombFeatMap()}. */
    @Override
    public void proc() {
        calculateCombFeatMap();
    }
}
