package io.github.conaim.sensory;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.robot.Sensor;
import java.util.Objects;

/**
 * The thesis's "Get Sensor" codelet (§6.1, §6.5: Get Sonar, Get Laser): each run it reads one
 * sensor of the body through {@link io.github.conaim.robot.OutsideCommunication} and writes the
 * reading into a memory object, stamped with the mind's clock. A sensor with no reading yet
 * (null) leaves the memory untouched.
 *
 * @param <T> the reading's type
 */
public class SensorReaderCodelet<T> extends Codelet {

    private final Sensor<T> sensor;
    private final MemoryObject memory;

    /**
     * @param sensor the body's sensor
     * @param memory the memory the readings go to
     */
    public SensorReaderCodelet(Sensor<T> sensor, MemoryObject memory) {
        this.sensor = Objects.requireNonNull(sensor, "sensor");
        this.memory = Objects.requireNonNull(memory, "memory");
        setName("Get[" + sensor.getName() + "]");
        addOutput(memory);
    }

    @Override
    public void accessMemoryObjects() {
        // bound at construction
    }

    @Override
    public void calculateActivation() {
        // always acts
    }

    @Override
    public void proc() {
        T reading = sensor.getData();
        if (reading != null) {
            memory.setI(reading);
        }
    }

    /** @return the memory the readings go to */
    public MemoryObject getMemory() {
        return memory;
    }
}
