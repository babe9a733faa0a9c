package io.github.conaim.agent;

import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * An immutable description of one field of an {@link Environment}'s observations or actions, as
 * Gymnasium's spaces describe them: its name, its shape and range, and what it means.
 * {@link Environment#observationSpace()} and {@link Environment#actionSpace()} are made of them.
 */
public sealed interface Space permits Space.Box, Space.Discrete, Space.Absent, Space.FlatBox {

    /** @return the field's name, as the observation's accessor names it */
    String name();

    /** @return what the field means, in words, its unit included */
    String meaning();

    /**
     * A value of this space drawn with {@code random} (Gymnasium's {@code Space.sample}): a box's
     * {@code double[]}, a discrete space's {@link Integer}, null for an absent field.
     *
     * @param random the generator, e.g. {@link Environment#random()}
     * @return a value {@link #containsValue} accepts
     */
    Object sample(RandomGenerator random);

    /**
     * @param value a field's value: {@code double[]} for a box, an {@link Integer} for a
     *              discrete space, null for an absent field
     * @return whether it lies in this space
     */
    boolean containsValue(Object value);

    /**
     * @return the number of reals this field takes in a flat observation
     *         ({@link ObservationSpace#flat()}): a box's size, 1 for a discrete space (its
     *         value), 0 for an absent field
     */
    int flatSize();

    /**
     * An array of reals, every element in {@code [low, high]} (either may be infinite when the
     * field has no bound).
     *
     * @param name    the field's name
     * @param shape   the array's dimensions (one: its length)
     * @param low     the least value an element takes
     * @param high    the greatest value an element takes
     * @param meaning what the values are
     */
    record Box(String name, List<Integer> shape, double low, double high, String meaning) implements Space {

        /** @throws IllegalArgumentException for an empty name, a dimension below 1, or low above high */
        public Box {
            requireName(name);
            shape = List.copyOf(shape);
            if (shape.isEmpty() || shape.stream().anyMatch(d -> d < 1)) {
                throw new IllegalArgumentException(name + ": the shape's dimensions must be positive, got " + shape);
            }
            if (Double.isNaN(low) || Double.isNaN(high) || low > high) {
                throw new IllegalArgumentException(name + ": needs low <= high, got [" + low + ", " + high + "]");
            }
            Objects.requireNonNull(meaning, "meaning");
        }

        /** @return the number of elements, the product of the shape's dimensions */
        public int size() {
            int n = 1;
            for (int d : shape) {
                n *= d;
            }
            return n;
        }

        /** @return whether the bounds are both finite */
        public boolean bounded() {
            return Double.isFinite(low) && Double.isFinite(high);
        }

        /**
         * Each element drawn as Gymnasium's {@code Box.sample} draws it: uniform in
         * {@code [low, high)} when both bounds are finite, {@code low + Exp(1)} or
         * {@code high − Exp(1)} when only one is, a standard normal when neither is.
         *
         * @return a new array of {@link #size()} elements in the box
         */
        @Override
        public double[] sample(RandomGenerator random) {
            double[] out = new double[size()];
            for (int i = 0; i < out.length; i++) {
                out[i] = sampleElement(low, high, random);
            }
            return out;
        }

        @Override
        public boolean containsValue(Object value) {
            return value instanceof double[] d && contains(d);
        }

        @Override
        public int flatSize() {
            return size();
        }

        /**
         * @param values a field's value
         * @return whether it has {@link #size()} elements, each in {@code [low, high]} (NaN is in no range)
         */
        public boolean contains(double[] values) {
            if (values == null || values.length != size()) {
                return false;
            }
            for (double v : values) {
                if (!(v >= low && v <= high)) {
                    return false;
                }
            }
            return true;
        }
    }

    /**
     * An integer among {@code count} consecutive values, {@code start} to {@code start + count − 1}
     * (Gymnasium's {@code Discrete(n, start)}).
     *
     * @param name    the field's name
     * @param start   the least value
     * @param count   how many values there are
     * @param meaning what the values are
     */
    record Discrete(String name, int start, int count, String meaning) implements Space {

        /** @throws IllegalArgumentException for an empty name or a count below 1 */
        public Discrete {
            requireName(name);
            if (count < 1) {
                throw new IllegalArgumentException(name + ": needs at least one value, got " + count);
            }
            Objects.requireNonNull(meaning, "meaning");
        }

        /** @return the least value, {@code start} */
        public int low() {
            return start;
        }

        /** @return the greatest value, {@code start + count − 1} */
        public int high() {
            return start + count - 1;
        }

        /** @return whether {@code value} is one of the values */
        public boolean contains(int value) {
            return value >= start && value <= high();
        }

        /** @return one of the values, each as likely */
        @Override
        public Integer sample(RandomGenerator random) {
            return start + random.nextInt(count);
        }

        @Override
        public boolean containsValue(Object value) {
            return value instanceof Integer i && contains(i);
        }

        @Override
        public int flatSize() {
            return 1;
        }
    }

    /**
     * A field this environment never fills: its observations hold null there (e.g. the laser and
     * the salience map of a non-attentive agent).
     *
     * @param name    the field's name
     * @param meaning why it is absent
     */
    record Absent(String name, String meaning) implements Space {

        /** @throws IllegalArgumentException for an empty name */
        public Absent {
            requireName(name);
            Objects.requireNonNull(meaning, "meaning");
        }

        /** @return null: the field holds nothing */
        @Override
        public Object sample(RandomGenerator random) {
            return null;
        }

        /** @return whether {@code value} is null */
        @Override
        public boolean containsValue(Object value) {
            return value == null;
        }

        @Override
        public int flatSize() {
            return 0;
        }
    }

    /**
     * A flat array of reals with bounds of its own per element: what an observation flattens to
     * ({@link ObservationSpace#flat()}, Gymnasium's {@code flatten_space} of a {@code Dict}).
     *
     * @param name    the space's name
     * @param low     each element's least value (copied)
     * @param high    each element's greatest value (copied)
     * @param labels  each element's name, e.g. {@code sonar[3]} (copied)
     * @param whole   per element, whether it takes whole numbers only (a discrete field's value; copied)
     * @param meaning what the values are
     */
    record FlatBox(String name, double[] low, double[] high, List<String> labels, boolean[] whole, String meaning)
            implements Space {

        /** @throws IllegalArgumentException on lengths that differ, no element, or low above high */
        public FlatBox {
            requireName(name);
            low = low.clone();
            high = high.clone();
            labels = List.copyOf(labels);
            whole = whole.clone();
            if (low.length == 0 || low.length != high.length || labels.size() != low.length
                    || whole.length != low.length) {
                throw new IllegalArgumentException(name + ": needs as many low and high bounds and labels, at least"
                        + " one, got " + low.length + ", " + high.length + " and " + labels.size());
            }
            for (int i = 0; i < low.length; i++) {
                if (Double.isNaN(low[i]) || Double.isNaN(high[i]) || low[i] > high[i]) {
                    throw new IllegalArgumentException(name + ": element " + labels.get(i) + " needs low <= high, got ["
                            + low[i] + ", " + high[i] + "]");
                }
            }
            Objects.requireNonNull(meaning, "meaning");
        }

        @Override
        public double[] low() {
            return low.clone();
        }

        @Override
        public double[] high() {
            return high.clone();
        }

        @Override
        public boolean[] whole() {
            return whole.clone();
        }

        /** @return the number of elements */
        public int size() {
            return low.length;
        }

        /**
         * @return whether {@code values} has {@link #size()} elements, each within its bounds and
         *         whole where {@link #whole()} says
         */
        public boolean contains(double[] values) {
            if (values == null || values.length != low.length) {
                return false;
            }
            for (int i = 0; i < values.length; i++) {
                if (!(values[i] >= low[i] && values[i] <= high[i]) || (whole[i] && values[i] != Math.rint(values[i]))) {
                    return false;
                }
            }
            return true;
        }

        /**
         * Each element drawn as {@link Box#sample} draws it, within its own bounds; an element that
         * flattens a discrete field is a whole number drawn uniformly among its values.
         */
        @Override
        public double[] sample(RandomGenerator random) {
            double[] out = new double[low.length];
            for (int i = 0; i < out.length; i++) {
                out[i] = whole[i] ? low[i] + random.nextInt((int) (high[i] - low[i]) + 1)
                        : sampleElement(low[i], high[i], random);
            }
            return out;
        }

        @Override
        public boolean containsValue(Object value) {
            return value instanceof double[] d && contains(d);
        }

        @Override
        public int flatSize() {
            return low.length;
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof FlatBox f && name.equals(f.name) && Arrays.equals(low, f.low)
                    && Arrays.equals(high, f.high) && labels.equals(f.labels) && Arrays.equals(whole, f.whole)
                    && meaning.equals(f.meaning);
        }

        @Override
        public int hashCode() {
            return Objects.hash(name, Arrays.hashCode(low), Arrays.hashCode(high), labels, Arrays.hashCode(whole),
                    meaning);
        }

        @Override
        public String toString() {
            return "FlatBox[" + name + ", " + low.length + " elements]";
        }
    }

    /** One real of {@code [low, high]} as Gymnasium's {@code Box.sample} draws it. */
    private static double sampleElement(double low, double high, RandomGenerator random) {
        boolean lo = Double.isFinite(low);
        boolean hi = Double.isFinite(high);
        if (lo && hi) {
            return low == high ? low : Math.min(high, low + (high - low) * random.nextDouble());
        }
        if (lo) {
            return low + random.nextExponential();
        }
        if (hi) {
            return high - random.nextExponential();
        }
        return random.nextGaussian();
    }

    private static void requireName(String name) {
        if (name == null || name.isBlank()) {
            throw new IllegalArgumentException("a space needs a name");
        }
    }
}
