package io.github.conaim.sensory;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.Objects;

/**
 * CONAIM's sensory memory codelet (thesis §6.1, Fig. 6.2, "SensorBuffer Codelet"): every run it
 * takes a deep copy of the reading held by a sensor memory and appends it to a bounded
 * {@link SensorBuffer} (SPEC §5: the last {@value #DEFAULT_CAPACITY} by default), which it holds
 * in its output memory object. Writing the buffer back into that memory each run stamps it with
 * the mind's clock and wakes publish-subscribe readers.
 *
 * <p>A run whose sensor memory is still empty (null) stores nothing. The thesis's buffer copied
 * through Java serialisation; this one uses a {@link SnapshotCopier}, so a {@code double[]}
 * costs one array copy.
 *
 * @param <T> the reading's type
 */
public class SensorBufferCodelet<T> extends BoundCodelet {

    /** SPEC §5: snapshots kept by default. */
    public static final int DEFAULT_CAPACITY = 50;

    private final Memory sensor;
    private final MemoryObject bufferMemory;
    private final Class<T> type;
    private final SnapshotCopier<T> copier;
    private final SensorBuffer<T> buffer;

    /**
     * @param sensor       the memory the sensing codelet writes readings into
     * @param bufferMemory the memory that will hold the {@link SensorBuffer}; set at once
     * @param type         the readings' type, checked at every run
     * @param copier       how a reading is deep-copied
     * @param capacity     snapshots kept, positive
     */
    public SensorBufferCodelet(Memory sensor, MemoryObject bufferMemory, Class<T> type, SnapshotCopier<T> copier,
            int capacity) {
        this.sensor = Objects.requireNonNull(sensor, "sensor");
        this.bufferMemory = Objects.requireNonNull(bufferMemory, "bufferMemory");
        this.type = Objects.requireNonNull(type, "type");
        this.copier = Objects.requireNonNull(copier, "copier");
        this.buffer = new SensorBuffer<>(capacity);
        setName("SensorBuffer[" + sensor.getName() + "]");
        addInput(sensor);
        addOutput(bufferMemory);
        bufferMemory.setI(buffer);
    }

    /**
     * A buffer of range readings ({@code double[]}), copied with {@link SnapshotCopier#DOUBLE_ARRAY}.
     *
     * @param sensor       the sensor memory, holding {@code double[]}
     * @param bufferMemory the memory that will hold the buffer
     * @param capacity     snapshots kept, positive
     * @return the codelet
     */
    public static SensorBufferCodelet<double[]> ofRanges(Memory sensor, MemoryObject bufferMemory, int capacity) {
        return new SensorBufferCodelet<>(sensor, bufferMemory, double[].class, SnapshotCopier.DOUBLE_ARRAY, capacity);
    }

    @Override
    public void proc() {
        Object info = sensor.getI();
        if (info == null) {
            return;
        }
        if (!type.isInstance(info)) {
            throw new IllegalStateException("sensor memory '" + sensor.getName() + "' holds a "
                    + info.getClass().getTypeName() + ", expected " + type.getTypeName());
        }
        Long stamp = sensor.getTimestamp();
        long t = stamp != null ? stamp : getMindClock().millis();
        buffer.add(new Snapshot<>(copier.copy(type.cast(info)), t));
        bufferMemory.setI(buffer);
    }

    /** @return the buffer this codelet fills (also held by its output memory) */
    public SensorBuffer<T> getBuffer() {
        return buffer;
    }

    /** @return the memory holding the buffer */
    public MemoryObject getBufferMemory() {
        return bufferMemory;
    }
}
