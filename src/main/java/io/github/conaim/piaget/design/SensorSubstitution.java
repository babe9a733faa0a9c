package io.github.conaim.piaget.design;

import java.util.Objects;
import java.util.Optional;

/**
 * How a design provides a sensor its catalog activity calls for (step 2 of Fig. 5.1). The thesis's
 * Pioneer "has no microphone and tact sensors", so §7.2 used the sonars and the laser in their
 * place; a design may also state that it deliberately leaves a sensor out (a control condition),
 * with the reason.
 *
 * @param catalogSensor the sensor as the catalog names it, e.g. "Tact (pressure sensors)"
 * @param device        the robot's device that stands in for it, or null when it is left out
 * @param reason        why this device, or why none
 */
public record SensorSubstitution(String catalogSensor, String device, String reason) {

    /** Checks that the catalog sensor and the reason are given. */
    public SensorSubstitution {
        Objects.requireNonNull(catalogSensor, "catalogSensor");
        Objects.requireNonNull(reason, "reason");
        if (catalogSensor.isBlank() || reason.isBlank()) {
            throw new IllegalArgumentException("a sensor substitution needs the catalog sensor and a reason");
        }
        if (device != null && device.isBlank()) {
            throw new IllegalArgumentException("a substitution's device must be null or a name, got a blank");
        }
    }

    /** @return the catalog sensor provided by {@code device} */
    public static SensorSubstitution by(String catalogSensor, String device, String reason) {
        return new SensorSubstitution(catalogSensor, Objects.requireNonNull(device, "device"), reason);
    }

    /** @return the catalog sensor deliberately not provided */
    public static SensorSubstitution omitted(String catalogSensor, String reason) {
        return new SensorSubstitution(catalogSensor, null, reason);
    }

    /** @return the standing-in device, empty when the sensor is left out */
    public Optional<String> standIn() {
        return Optional.ofNullable(device);
    }
}
