package io.github.conaim.sensory;

/**
 * Makes the deep copy a {@link SensorBufferCodelet} stores, so that later writes to the sensor's
 * memory (or to the object it holds) cannot change what the buffer remembers.
 *
 * <p>The thesis's buffer copied through Java serialisation (§6.1.1); here each type brings its own
 * copier, which is both faster and explicit about what "deep" means for that type.
 *
 * @param <T> the reading's type
 */
@FunctionalInterface
public interface SnapshotCopier<T> {

    /** Copies range readings: a fresh {@code double[]} with the same elements. */
    SnapshotCopier<double[]> DOUBLE_ARRAY = double[]::clone;

    /**
     * @param original the reading held by the sensor memory, never null
     * @return a copy sharing no mutable state with {@code original}
     */
    T copy(T original);

    /**
     * A copier for immutable types (records of finals, strings, boxed numbers): the reading itself.
     *
     * @param <T> an immutable type
     * @return the identity copier
     */
    static <T> SnapshotCopier<T> immutable() {
        return original -> original;
    }
}
