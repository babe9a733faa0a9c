package io.github.conaim.cst.attention;

import io.github.conaim.core.Memory;
import io.github.conaim.sensory.TimedMap;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * Between CST's maps (lists of floats) and this library's ({@link TimedMap}).
 *
 * <p>{@link CFM} reads {@code TimedMap} feature maps itself; {@link RowToTimedMapCodelet} turns a
 * CST map into a {@code TimedMap} for this library's salience map, winner-takes-all and
 * inhibition of return.
 */
public final class CstMaps {

    private CstMaps() {
    }

    /**
     * @param cstMap    a CST map: a row of numbers, a list of rows (the last is taken), a
     *                  {@code float[]}/{@code double[]} or a {@code TimedMap}
     * @param memory    the memory it was read from, for the message of a wrong shape
     * @param timestamp the time of the map made, mind-clock ms
     * @return the map, or null when the memory holds nothing (null or an empty list)
     * @throws IllegalStateException naming the memory when it holds anything else
     */
    public static TimedMap toTimedMap(Object cstMap, Memory memory, long timestamp) {
        if (memory == null) {
            throw new IllegalArgumentException("CstMaps.toTimedMap: the memory it was read from is null");
        }
        float[] row = CstSupport.newestRow(cstMap, memory, "CstMaps");
        if (row == null) {
            return null;
        }
        double[] v = new double[row.length];
        for (int i = 0; i < v.length; i++) {
            v[i] = row[i];
        }
        return new TimedMap(v, timestamp);
    }

    /**
     * @param map a map of this library
     * @return its values as CST's row, a list of floats (each value rounded to float)
     */
    public static CopyOnWriteArrayList<Float> toRow(TimedMap map) {
        if (map == null) {
            throw new IllegalArgumentException("CstMaps.toRow: the map is null");
        }
        float[] f = new float[map.size()];
        for (int i = 0; i < f.length; i++) {
            f[i] = (float) map.get(i);
        }
        return CstSupport.toList(f);
    }
}
