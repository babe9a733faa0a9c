package io.github.conaim.sensory;

import java.util.Objects;

/**
 * One entry of a {@link SensorBuffer}: a deep copy of a sensor reading and the time it was taken.
 *
 * <p>The value is the buffer's own copy, shared by every reader: treat it as read-only (for a
 * {@code double[]}, do not write into the array). That is what keeps the per-cycle path free of
 * further copies.
 *
 * @param <T>       the reading's type
 * @param value     the copied reading
 * @param timestamp the sensor memory's timestamp when the copy was taken, mind-clock ms
 */
public record Snapshot<T>(T value, long timestamp) {

    /** @throws NullPointerException if {@code value} is null */
    public Snapshot {
        Objects.requireNonNull(value, "value");
    }
}
