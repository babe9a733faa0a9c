package io.github.conaim.piaget.design;

import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

/**
 * Step 2 of Fig. 5.1, "Define robotics equivalent": the robot's sensors and actuators the
 * experiment needs, how the sensors its catalog activities call for are provided, and the
 * environment it runs in.
 *
 * @param environment   the scene, e.g. "closed arena with walls and static objects (Fig. 7.6a)"
 * @param devices       the sensors and actuators, names unique
 * @param substitutions how each catalog sensor not on the robot is stood in for (or left out)
 */
public record RoboticsEquivalent(String environment, List<Device> devices, List<SensorSubstitution> substitutions) {

    /** Checks that there is an environment, at least one device and no duplicate names. */
    public RoboticsEquivalent {
        Objects.requireNonNull(environment, "environment");
        devices = List.copyOf(devices);
        substitutions = List.copyOf(substitutions);
        if (environment.isBlank()) {
            throw new IllegalArgumentException("a robotics equivalent needs an environment");
        }
        if (devices.isEmpty()) {
            throw new IllegalArgumentException("a robotics equivalent needs at least one device");
        }
        Set<String> names = new HashSet<>();
        for (Device d : devices) {
            if (!names.add(d.name())) {
                throw new IllegalArgumentException("device '" + d.name() + "' is declared twice");
            }
        }
        Set<String> sensors = new HashSet<>();
        for (SensorSubstitution s : substitutions) {
            if (!sensors.add(s.catalogSensor())) {
                throw new IllegalArgumentException("catalog sensor '" + s.catalogSensor() + "' is substituted twice");
            }
        }
    }

    /** @return the device of that name, if declared */
    public Optional<Device> device(String name) {
        return devices.stream().filter(d -> d.name().equals(name)).findFirst();
    }

    /** @return the substitution for a catalog sensor (names compared ignoring case), if declared */
    public Optional<SensorSubstitution> substitutionFor(String catalogSensor) {
        return substitutions.stream().filter(s -> s.catalogSensor().equalsIgnoreCase(catalogSensor)).findFirst();
    }

    /** @return the sensors */
    public List<Device> sensors() {
        return devices.stream().filter(d -> d.kind() == Device.Kind.SENSOR).toList();
    }

    /** @return the actuators */
    public List<Device> actuators() {
        return devices.stream().filter(d -> d.kind() == Device.Kind.ACTUATOR).toList();
    }
}
