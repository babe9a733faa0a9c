package io.github.conaim.cst.sensory;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.MemoryObject;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.Serializable;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * CST 1.6's sensor buffer ({@code br.unicamp.cst.sensory.SensorBufferCodelet}), with CST's
 * constructor, memory names and update rule: every run appends a deep copy of the sensor memory
 * object (its name, id, evaluation, timestamp and a copy of its information) to the list held
 * by the buffer memory, dropping the oldest copy when the list holds {@code maxcpcty}, and
 * writes the list back into the buffer memory (which stamps it and wakes its observers).
 *
 * <p>The information is copied as CST copies it, by Java serialisation; immutable values
 * (boxed numbers, strings, booleans) are shared, and primitive arrays cloned, which is the same
 * thing. Information that is not {@link Serializable} gets an {@link IllegalStateException}
 * naming the memory (CST logs the failure and buffers a null). A buffer memory that holds
 * nothing gets a new list.
 *
 * <p>As CST, unless {@linkplain #setStrict(boolean) strict}, the list the buffer memory holds is
 * changed in place (not thread-safe when it is not: readers on other threads may see it change)
 * and, in threaded mode, each run starts with a 10 ms pause; both are logged once at WARN.
 * Strict, each run publishes a new list and does not pause. This class is
 * {@code io.github.conaim.cst.sensory}'s; this library's own buffer is
 * {@link io.github.conaim.sensory.SensorBufferCodelet}.
 */
public class SensorBufferCodelet extends Codelet {

    private static final Logger LOG = LoggerFactory.getLogger(SensorBufferCodelet.class);
    private static final AtomicBoolean PACE_WARNED = new AtomicBoolean();
    private static final AtomicBoolean IN_PLACE_WARNED = new AtomicBoolean();
    /** CST's pause at the start of a threaded run, ms. */
    static final long CST_SLEEP_MS = 10;

    private MemoryObject sensor_input;
    private MemoryObject buffer_output;
    private final String sensorName;
    private final String bufferName;
    private final int maxcapacity;

    /**
     * @param sensorName the input sensor memory's name
     * @param bufferName the output buffer memory's name
     * @param maxcpcty   the most copies the buffer keeps, positive
     * @throws IllegalArgumentException if {@code maxcpcty} is not positive
     */
    public SensorBufferCodelet(String sensorName, String bufferName, int maxcpcty) {
        super();
        if (sensorName == null || bufferName == null) {
            throw new IllegalArgumentException("SensorBufferCodelet: " + (sensorName == null ? "sensorName, the sensor"
                    + " memory's name," : "bufferName, the buffer memory's name,") + " is null");
        }
        if (maxcpcty <= 0) {
            throw new IllegalArgumentException("SensorBufferCodelet '" + bufferName
                    + "': the buffer's capacity must be positive, got " + maxcpcty);
        }
        this.bufferName = bufferName;
        this.sensorName = sensorName;
        maxcapacity = maxcpcty;
        setName("SensorBufferCodelet[" + bufferName + "]");
    }

    /**
     * Binds the input memory named {@code sensorName} and the output named {@code bufferName}.
     *
     * @throws IllegalStateException naming the memory when either is missing
     */
    @Override
    public void accessMemoryObjects() {
        sensor_input = requireInput(sensorName, MemoryObject.class);
        buffer_output = requireOutput(bufferName, MemoryObject.class);
    }

    @Override
    public void calculateActivation() {
        // CST does not use the activation here
    }

    /** Appends a copy of the sensor memory to the buffer and writes the buffer back. */
    @Override
    @SuppressWarnings("unchecked")
    public void proc() {
        pace();
        if (sensor_input == null || buffer_output == null) {
            accessMemoryObjects();
        }
        Object held = buffer_output.getI();
        if (held != null && !(held instanceof List)) {
            throw new IllegalStateException(getName() + ": buffer memory '" + buffer_output.getName() + "' holds a "
                    + held.getClass().getTypeName() + ", expected a List");
        }
        MemoryObject copy = copyOf(sensor_input);
        if (isStrict() || held == null) {
            List<Object> next = new CopyOnWriteArrayList<>();
            if (held != null) {
                next.addAll((List<Object>) held);
            }
            while (next.size() >= maxcapacity) {
                next.remove(0);
            }
            next.add(copy);
            buffer_output.setI(next);
            return;
        }
        if (IN_PLACE_WARNED.compareAndSet(false, true)) {
            LOG.warn("SensorBufferCodelet changes the list its buffer memory holds in place, as CST does, while other "
                    + "codelets may read it; setStrict(true) publishes a new list instead");
        }
        List<Object> list = (List<Object>) held;
        if (list.size() == maxcapacity) {
            list.remove(0);
        }
        list.add(copy);
        buffer_output.setI(list); // stamps the buffer and wakes its observers
    }

    private void pace() {
        if (isStrict() || !isRunning()) {
            return;
        }
        if (PACE_WARNED.compareAndSet(false, true)) {
            LOG.warn("SensorBufferCodelet sleeps {} ms at the start of every threaded run, as CST does; "
                    + "setStrict(true) removes the pause", CST_SLEEP_MS);
        }
        try {
            Thread.sleep(CST_SLEEP_MS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt(); // as CST: the run goes on
        }
    }

    /** A memory object like {@code m}, with a deep copy of its information and no observers. */
    private MemoryObject copyOf(MemoryObject m) {
        MemoryObject copy = new MemoryObject(m.getName(), m.getClock());
        copy.setId(m.getId());
        copy.setEvaluation(m.getEvaluation());
        copy.setI(deepCopy(m.getI(), m));
        copy.setTimestamp(m.getTimestamp());
        return copy;
    }

    private Object deepCopy(Object info, MemoryObject m) {
        if (info == null || info instanceof Number && info.getClass().getName().startsWith("java.lang.")
                || info instanceof String || info instanceof Boolean || info instanceof Character) {
            return info; // immutable
        }
        if (info instanceof double[]) {
            return ((double[]) info).clone();
        }
        if (info instanceof float[]) {
            return ((float[]) info).clone();
        }
        if (info instanceof int[]) {
            return ((int[]) info).clone();
        }
        if (!(info instanceof Serializable)) {
            throw new IllegalStateException(getName() + ": sensor memory '" + m.getName() + "' holds a "
                    + info.getClass().getTypeName() + ", which is not Serializable; the buffer copies it by serialisation");
        }
        try {
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
                out.writeObject(info);
            }
            try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
                return in.readObject();
            }
        } catch (IOException | ClassNotFoundException e) {
            throw new IllegalStateException(getName() + ": could not copy what sensor memory '" + m.getName()
                    + "' holds, a " + info.getClass().getTypeName() + ": " + e, e);
        }
    }

    /** @return the input sensor memory's name */
    public String getSensorName() {
        return sensorName;
    }

    /** @return the output buffer memory's name */
    public String getBufferName() {
        return bufferName;
    }

    /** @return the most copies the buffer keeps */
    public int getMaxCapacity() {
        return maxcapacity;
    }
}
