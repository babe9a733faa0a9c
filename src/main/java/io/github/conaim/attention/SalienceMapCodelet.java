package io.github.conaim.attention;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.TimedMap;
import java.util.Objects;

/**
 * CONAIM's salience map (thesis §3.2.1, §6.1; SPEC §5): {@code L[n] = C[n] · M[n]}, the combined
 * feature map times the attentional map, point to point.
 *
 * <p>Runs before the {@link DecisionMakingCodelet} of the same cycle, so the attentional map it
 * reads is the one the decision maker left in the previous cycle: {@code L(t) = C(t) ⊙ M(t−1)}.
 * An attentional memory that is still empty counts as all ones (M before the first cycle).
 * A run with no combined map yet writes nothing.
 */
public class SalienceMapCodelet extends BoundCodelet {

    private final Memory combined;
    private final Memory attentional;
    private final MemoryObject salience;
    private final double[] scratch;

    /**
     * @param combined    the memory holding C, a {@link TimedMap}
     * @param attentional the memory holding M, a {@link TimedMap} (or null: all ones)
     * @param salience    the memory that receives L
     * @param dimension   the maps' dimension
     */
    public SalienceMapCodelet(Memory combined, Memory attentional, MemoryObject salience, int dimension) {
        if (dimension <= 0) {
            throw new IllegalArgumentException("map dimension must be positive, got " + dimension);
        }
        this.combined = Objects.requireNonNull(combined, "combined");
        this.attentional = Objects.requireNonNull(attentional, "attentional");
        this.salience = Objects.requireNonNull(salience, "salience");
        this.scratch = new double[dimension];
        setName("SalienceMap");
        addInput(combined);
        addInput(attentional);
        addOutput(salience);
    }

    @Override
    public void proc() {
        TimedMap c = map(combined);
        if (c == null) {
            return;
        }
        TimedMap m = map(attentional);
        for (int n = 0; n < scratch.length; n++) {
            scratch[n] = c.get(n) * (m == null ? AttentionalMap.BASELINE : m.get(n));
        }
        salience.setI(new TimedMap(scratch, getMindClock().millis()));
    }

    private TimedMap map(Memory mem) {
        Object info = mem.getI();
        if (info == null) {
            return null;
        }
        if (!(info instanceof TimedMap)) {
            throw new IllegalStateException("memory '" + mem.getName() + "' holds a " + info.getClass().getTypeName()
                    + ", expected a TimedMap");
        }
        TimedMap m = (TimedMap) info;
        if (m.size() != scratch.length) {
            throw new IllegalStateException("map '" + mem.getName() + "' has dimension " + m.size()
                    + ", the salience map " + scratch.length);
        }
        return m;
    }

    /** @return the memory that receives L */
    public MemoryObject getSalienceMemory() {
        return salience;
    }
}
