package io.github.conaim.piaget.design;

import java.util.Objects;

/**
 * A sensor or actuator of the robot an experiment runs on (step 2 of Fig. 5.1), e.g. the Pioneer
 * P3-DX's eight front sonars or its left wheel.
 *
 * @param name        the name course steps refer to it by, e.g. "Sonar"
 * @param kind        sensor or actuator
 * @param description what it measures or moves, with range and resolution
 */
public record Device(String name, Kind kind, String description) {

    /** Whether the device senses or acts. */
    public enum Kind {
        /** Reads the world. */
        SENSOR,
        /** Acts on the world. */
        ACTUATOR
    }

    /** Checks that name and description are given. */
    public Device {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(description, "description");
        if (name.isBlank()) {
            throw new IllegalArgumentException("a device needs a name");
        }
    }

    /** @return a sensor */
    public static Device sensor(String name, String description) {
        return new Device(name, Kind.SENSOR, description);
    }

    /** @return an actuator */
    public static Device actuator(String name, String description) {
        return new Device(name, Kind.ACTUATOR, description);
    }
}
