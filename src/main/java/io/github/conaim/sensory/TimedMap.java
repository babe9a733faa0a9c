package io.github.conaim.sensory;

import java.util.Arrays;
import java.util.Objects;

/**
 * An immutable map of CONAIM's attentional system: {@code n} doubles and the mind-clock time at
 * which they were computed. Feature maps, the combined feature map, the salience map and the
 * attentional map (thesis §3.2.1) are all held in memory objects as {@code TimedMap}s, so any
 * codelet, on any thread, can read them without copying or locking.
 *
 * <p>The constructor copies its array and no accessor exposes the internal one.
 */
public final class TimedMap {

    private final double[] values;
    private final long timestamp;

    /**
     * @param values    the map's values; copied
     * @param timestamp the mind-clock time, ms, of the cycle that computed them
     */
    public TimedMap(double[] values, long timestamp) {
        this.values = Objects.requireNonNull(values, "values").clone();
        this.timestamp = timestamp;
    }

    /**
     * @param size      the map's dimension
     * @param value     every element's value
     * @param timestamp the mind-clock time, ms
     * @return a map with every element equal to {@code value}
     */
    public static TimedMap filled(int size, double value, long timestamp) {
        double[] v = new double[size];
        Arrays.fill(v, value);
        return new TimedMap(v, timestamp);
    }

    /** @return the map's dimension */
    public int size() {
        return values.length;
    }

    /**
     * @param index 0-based
     * @return the value at {@code index}
     */
    public double get(int index) {
        return values[index];
    }

    /** @return a copy of the values */
    public double[] toArray() {
        return values.clone();
    }

    /**
     * Copies the values into {@code dst} without allocating.
     *
     * @param dst an array of at least {@link #size()} elements
     */
    public void copyInto(double[] dst) {
        System.arraycopy(values, 0, dst, 0, values.length);
    }

    /** @return the mind-clock time, ms, at which the values were computed */
    public long getTimestamp() {
        return timestamp;
    }

    /**
     * Winner-takes-all over the map: NaN elements are ignored, ties go to the lowest index.
     *
     * @return the index of the greatest value, or -1 for an empty or all-NaN map
     */
    public int argmax() {
        int best = -1;
        double max = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < values.length; i++) {
            double v = values[i];
            if (v > max || (best < 0 && v == max)) {
                max = v;
                best = i;
            }
        }
        return best;
    }

    /** @return the greatest value, NaN for an empty or all-NaN map */
    public double max() {
        int i = argmax();
        return i < 0 ? Double.NaN : values[i];
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof TimedMap)) {
            return false;
        }
        TimedMap m = (TimedMap) o;
        return timestamp == m.timestamp && Arrays.equals(values, m.values);
    }

    @Override
    public int hashCode() {
        return 31 * Long.hashCode(timestamp) + Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        return "TimedMap[t=" + timestamp + ", " + Arrays.toString(values) + "]";
    }
}
