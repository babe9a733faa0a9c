package io.github.conaim.agent;

import java.util.List;
import java.util.Objects;

/**
 * An immutable description of one field of an {@link Environment}'s observations or actions, as
 * Gymnasium's spaces describe them: its name, its shape and range, and what it means.
 * {@link Environment#observationSpace()} and {@link Environment#actionSpace()} are made of them.
 */
public sealed interface Space permits Space.Box, Space.Discrete, Space.Absent {

    /** @return the field's name, as the observation's accessor names it */
    String name();

    /** @return what the field means, in words, its unit included */
    String meaning();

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
    }

    private static void requireName(String name) {
        if (name == null || name.isBlank()) {
            throw new IllegalArgumentException("a space needs a name");
        }
    }
}
