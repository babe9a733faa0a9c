package io.github.conaim.cst.attention;

import io.github.conaim.core.MemoryObject;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * CST 1.6's combined feature map ({@code br.unicamp.cst.attention.CFM}), with CST's constructor
 * and update rule. For each element {@code j} of the combined map, with feature maps
 * {@code F_k} and weights {@code w_k}, in float arithmetic as CST:
 * <pre>
 * C[j] = Σ_k w_k · F_k[j]
 * TYPE[j] = 1 (top-down) if Σ_{k ≥ 4} w_k · F_k[j] &gt; Σ_{k &lt; 4} w_k · F_k[j], else 0 (bottom-up)
 * </pre>
 * CST's convention: the first four feature maps are bottom-up, any further ones top-down.
 *
 * <p>Each run publishes C, a list of {@code CFMdim} floats, in {@value #COMB_FM}; the row of
 * types is appended to the list {@value #TYPE} holds (dropping its first row when it holds
 * {@code timeWin}). While the weights or some feature map hold nothing, C is all zeros. The run
 * is counted in {@link #steps} either way.
 *
 * <p>A feature map memory may hold CST's list of rows (its last row is read), one row of numbers
 * (what {@link BottomUpFM} and {@link TopDownFM} publish), a {@code float[]}/{@code double[]} or
 * a {@code io.github.conaim.sensory.TimedMap} (this library's feature maps); the weights may be
 * a list of numbers, a {@code float[]} or a {@code double[]}. CST reads only its own list shapes.
 */
public class CFM extends CombFeatMapCodelet {

    private static final Logger LOG = LoggerFactory.getLogger(CFM.class);
    private static final AtomicBoolean PACE_WARNED = new AtomicBoolean();
    /** CST's pause at the start of a threaded run, ms. */
    static final long CST_SLEEP_MS = 300;
    private static final int BOTTOM_UP = 0;
    private static final int TOP_DOWN = 1;
    /** CST: feature maps from this index on are top-down. */
    static final int FIRST_TOP_DOWN = 4;

    private int time_graph;
    /** Runs since the last {@link #resetTriggers()}. */
    public volatile int steps;
    private final boolean print_to_file;
    private final boolean debug;

    /**
     * @param featmapsnames the feature maps' names
     * @param timeWin       the time window, the size of a buffer
     * @param CFMdim        the dimension of the combined map
     * @param print_to_file CST's switch: append C and TYPE's rows to {@code tests/CFM.txt} and
     *                      {@code tests/winnerType.txt} under the working directory
     * @param debug         CST's switch: log the inputs' timestamps at INFO
     * @throws IllegalArgumentException if {@code CFMdim} is not positive or there is no feature map
     */
    public CFM(CopyOnWriteArrayList<String> featmapsnames, int timeWin, int CFMdim, boolean print_to_file,
            boolean debug) {
        super(featmapsnames, timeWin, CFMdim);
        if (CFMdim <= 0) {
            throw new IllegalArgumentException("CFM: CFMdim must be positive, got " + CFMdim);
        }
        if (featmapsnames == null || featmapsnames.isEmpty()) {
            throw new IllegalArgumentException("CFM: needs at least one feature map name");
        }
        if (featmapsnames.contains(null)) {
            throw new IllegalArgumentException("CFM: featmapsnames holds null at index " + featmapsnames.indexOf(null)
                    + "; each is a feature map memory's name");
        }
        if (timeWin <= 0) {
            throw new IllegalArgumentException("CFM: timeWin, the number of rows the time window holds, must be"
                    + " positive, got " + timeWin);
        }
        this.time_graph = 0;
        this.print_to_file = print_to_file;
        this.steps = 0;
        this.debug = debug;
        setName("CFM");
    }

    /** Sets {@link #steps} back to 0. */
    public void resetTriggers() {
        steps = 0;
    }

    /** Computes C and the winners' types from the feature maps and the weights, and publishes them. */
    @Override
    @SuppressWarnings("unchecked")
    public void calculateCombFeatMap() {
        CstSupport.pace(this, CST_SLEEP_MS, PACE_WARNED);
        if (comb_feature_mapMO == null || winnersType == null) {
            accessMemoryObjects();
        }
        if (comb_feature_mapMO == null) {
            throw new IllegalStateException("codelet '" + getName() + "' needs an output memory named '" + COMB_FM + "'");
        }
        if (winnersType == null) {
            throw new IllegalStateException("codelet '" + getName() + "' needs an output memory named '" + TYPE + "'");
        }
        CopyOnWriteArrayList<Float> row = CstSupport.zeros(CFMdimension);
        CopyOnWriteArrayList<Integer> types = CstSupport.intZeros(CFMdimension);
        CstSupport.appendToPrevious(this, comb_feature_mapMO, row, timeWindow);
        if (isStrict()) {
            Object held = winnersType.getI();
            List<Object> window = new CopyOnWriteArrayList<>();
            if (held instanceof List) {
                window.addAll((List<Object>) held);
            }
            if (window.size() >= timeWindow && !window.isEmpty()) {
                window.remove(0);
            }
            combine(row, types);
            window.add(types);
            winnersType.setI(window);
        } else {
            CstSupport.appendToPrevious(this, winnersType, types, timeWindow);
            combine(row, types);
        }
        if (debug) {
            LOG.info("{} received {} maps as inputs", getName(), feat_maps_names.size());
            for (int i = 0; i < feature_maps.size(); i++) {
                MemoryObject in = feature_maps.get(i);
                LOG.info("{} {}: steps {}, timestamp {}", i, feat_maps_names.get(i), steps, in.getTimestamp());
            }
        }
        comb_feature_mapMO.setI(row);
        if (debug) {
            LOG.info("{}: steps {}, timestamp after {}", getName(), steps, comb_feature_mapMO.getTimestamp());
        }
        if (print_to_file) {
            CstSupport.printToFile(row, "tests/CFM.txt", time_graph);
            CstSupport.printToFile(types, "tests/winnerType.txt", time_graph);
            time_graph++;
        }
        steps++;
    }

    private void combine(CopyOnWriteArrayList<Float> row, CopyOnWriteArrayList<Integer> types) {
        float[] w = CstSupport.numbers(weights.getI());
        if (weights.getI() != null && w == null) {
            throw new IllegalStateException(getName() + ": weights memory '" + weights.getName() + "' holds a "
                    + weights.getI().getClass().getTypeName() + ", expected a List of numbers, a float[] or a double[]");
        }
        if (w == null) {
            return; // CST: no weights yet, C stays zero
        }
        int k = feat_maps_names.size();
        float[][] maps = new float[k][];
        for (int i = 0; i < k; i++) {
            MemoryObject m = feature_maps.get(i);
            maps[i] = CstSupport.newestRow(m.getI(), m, getName());
            if (maps[i] == null) {
                return; // CST: a feature map holds nothing yet, C stays zero
            }
            if (maps[i].length > CFMdimension && isStrict()) {
                throw new IllegalStateException(getName() + ": feature map memory '" + m.getName() + "' has a row of "
                        + maps[i].length + " values, longer than the combined map's " + CFMdimension + " (CST reads"
                        + " its first ones; strict refuses it)");
            }
            if (maps[i].length < CFMdimension) {
                throw new IllegalStateException(getName() + ": feature map memory '" + m.getName() + "' has a row of "
                        + maps[i].length + " values, the combined map " + CFMdimension);
            }
        }
        if (w.length > k && isStrict()) {
            throw new IllegalStateException(getName() + ": weights memory '" + weights.getName() + "' has " + w.length
                    + " weights for " + k + " feature maps (CST reads the first ones; strict refuses the others)");
        }
        if (w.length < k) {
            throw new IllegalStateException(getName() + ": weights memory '" + weights.getName() + "' has " + w.length
                    + " weights for " + k + " feature maps");
        }
        for (int j = 0; j < CFMdimension; j++) {
            float c = 0;
            float top = 0;
            float bottom = 0;
            for (int i = 0; i < k; i++) {
                float p = w[i] * maps[i][j];
                c += p;
                if (i >= FIRST_TOP_DOWN) {
                    top += p;
                } else {
                    bottom += p;
                }
            }
            row.set(j, c);
            types.set(j, top > bottom ? TOP_DOWN : BOTTOM_UP);
        }
    }
}
