package io.github.conaim.cst.attention;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.TimedMap;
import java.util.Objects;

/**
 * Feeds a CST map to this library's attention: each run reads the map a memory holds (e.g.
 * {@link CFM}'s {@value CombFeatMapCodelet#COMB_FM}, a list of floats) and writes it as a
 * {@link TimedMap}, stamped with the mind's clock, into another memory, which
 * {@link io.github.conaim.attention.SalienceMapCodelet} can read as its combined map. A run in
 * which the map memory holds nothing writes nothing.
 */
public class RowToTimedMapCodelet extends BoundCodelet {

    private final Memory row;
    private final MemoryObject out;
    private final int dimension;

    /**
     * @param row       the memory holding the CST map
     * @param out       the memory that receives the {@code TimedMap}
     * @param dimension the map's dimension
     * @throws IllegalArgumentException if {@code dimension} is not positive
     */
    public RowToTimedMapCodelet(Memory row, MemoryObject out, int dimension) {
        if (dimension <= 0) {
            throw new IllegalArgumentException("map dimension must be positive, got " + dimension);
        }
        this.row = Objects.requireNonNull(row, "row");
        this.out = Objects.requireNonNull(out, "out");
        this.dimension = dimension;
        setName("RowToTimedMap[" + row.getName() + "]");
        addInput(row);
        addOutput(out);
    }

    /**
     * @throws IllegalStateException naming the memory when its map is not of the dimension
     */
    @Override
    public void proc() {
        TimedMap m = CstMaps.toTimedMap(row.getI(), row, getMindClock().millis());
        if (m == null) {
            return;
        }
        if (m.size() != dimension) {
            throw new IllegalStateException(getName() + ": map memory '" + row.getName() + "' has dimension " + m.size()
                    + ", expected " + dimension);
        }
        out.setI(m);
    }
}
