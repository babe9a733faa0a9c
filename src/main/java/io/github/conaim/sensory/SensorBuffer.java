package io.github.conaim.sensory;

import java.util.ArrayList;
import java.util.List;

/**
 * CONAIM's sensory memory for one sensor: a bounded FIFO of the last {@link #capacity()}
 * {@link Snapshot}s, the oldest dropped first. A ring buffer, so adding never allocates.
 *
 * <p>Thread-safe; every method locks the buffer itself. To read several snapshots consistently
 * (e.g. the newest and the one before, for a temporal difference) hold the buffer's monitor:
 * {@code synchronized (buffer) { a = buffer.get(0); b = buffer.get(1); }}.
 *
 * @param <T> the reading's type
 */
public final class SensorBuffer<T> {

    private final Snapshot<?>[] ring;
    private int head; // index where the next snapshot goes
    private int size;

    /**
     * @param capacity how many snapshots are kept, positive
     * @throws IllegalArgumentException if {@code capacity} is not positive
     */
    public SensorBuffer(int capacity) {
        if (capacity <= 0) {
            throw new IllegalArgumentException("buffer capacity must be positive, got " + capacity);
        }
        ring = new Snapshot<?>[capacity];
    }

    /**
     * Appends a snapshot, dropping the oldest when the buffer is full.
     *
     * @param snapshot the new newest snapshot
     */
    public synchronized void add(Snapshot<T> snapshot) {
        ring[head] = java.util.Objects.requireNonNull(snapshot, "snapshot");
        head = (head + 1) % ring.length;
        if (size < ring.length) {
            size++;
        }
    }

    /** @return how many snapshots are held, at most {@link #capacity()} */
    public synchronized int size() {
        return size;
    }

    /** @return the most snapshots the buffer keeps */
    public int capacity() {
        return ring.length;
    }

    /**
     * @param age 0 for the newest snapshot, 1 for the one before, ...
     * @return that snapshot
     * @throws IndexOutOfBoundsException if {@code age} is not in [0, size)
     */
    @SuppressWarnings("unchecked")
    public synchronized Snapshot<T> get(int age) {
        if (age < 0 || age >= size) {
            throw new IndexOutOfBoundsException("snapshot age " + age + " outside [0, " + size + ")");
        }
        int i = Math.floorMod(head - 1 - age, ring.length);
        return (Snapshot<T>) ring[i];
    }

    /** @return the newest snapshot, or null when the buffer is empty */
    public synchronized Snapshot<T> latest() {
        return size == 0 ? null : get(0);
    }

    /** @return the snapshots, oldest first, as a new list */
    public synchronized List<Snapshot<T>> toList() {
        List<Snapshot<T>> out = new ArrayList<>(size);
        for (int age = size - 1; age >= 0; age--) {
            out.add(get(age));
        }
        return out;
    }

    /** Forgets every snapshot (e.g. when an episode restarts). */
    public synchronized void clear() {
        java.util.Arrays.fill(ring, null);
        head = 0;
        size = 0;
    }

    @Override
    public synchronized String toString() {
        return "SensorBuffer[" + size + "/" + ring.length + "]";
    }
}
