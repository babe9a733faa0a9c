package io.github.conaim.robot.codelets;

import io.github.conaim.core.Memory;
import io.github.conaim.robot.Sensor;

/**
 * Reads any sensor into a memory every cycle: the Get Sonar / Get Laser pattern for sensors the
 * thesis's robot did not have (a bumper ring, microphones). Insert it in the {@code SENSING} phase.
 *
 * @param <T> the reading's type
 */
public final class GetSensorCodelet<T> extends SensorCodelet<T> {

    /**
     * @param sensor the sensor to read
     * @param output the memory its readings go to (added as this codelet's output)
     */
    public GetSensorCodelet(Sensor<T> sensor, Memory output) {
        super(sensor, output.getName(), "Get[" + sensor.getName() + "]");
        addOutput(output);
    }
}
