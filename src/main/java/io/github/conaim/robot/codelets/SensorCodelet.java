package io.github.conaim.robot.codelets;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.robot.Sensor;

/**
 * Copies one sensor's reading into an output memory every cycle: the common part of the thesis's
 * Get Sonar, Get Laser and Ground Truth codelets (§6.5, Fig. 6.7). Insert it in the
 * {@code SENSING} phase: it reads what the body sensed at its last step (or reset), since a cycle
 * steps the mind first and the body after it.
 *
 * @param <T> the reading's type
 */
public abstract class SensorCodelet<T> extends Codelet {

    private final Sensor<T> sensor;
    private final String outputName;
    private Memory output;

    /**
     * @param sensor     the sensor to read
     * @param outputName the name of the output memory the reading goes to
     * @param name       the codelet's name
     */
    protected SensorCodelet(Sensor<T> sensor, String outputName, String name) {
        this.sensor = java.util.Objects.requireNonNull(sensor, "sensor");
        this.outputName = java.util.Objects.requireNonNull(outputName, "outputName");
        setName(name);
    }

    /** @return the name of the output memory */
    public String getOutputName() {
        return outputName;
    }

    /** @throws IllegalStateException if no output memory has the expected name */
    @Override
    public void accessMemoryObjects() {
        if (output == null) {
            output = requireOutput(outputName);
        }
    }

    /** Sensor codelets always run: nothing to compute. */
    @Override
    public void calculateActivation() {
        // always active
    }

    @Override
    public void proc() {
        output.setI(sensor.getData());
    }
}
