package io.github.conaim.robot;

import java.util.Objects;
import java.util.function.Supplier;

/** Ready-made {@link Sensor}s for bodies that already hold their readings. */
public final class Sensors {

    private Sensors() {
    }

    /**
     * @param name the sensor's name
     * @param data gives the latest reading each time it is asked
     * @param <T>  the reading's type
     * @return a sensor reading {@code data}
     */
    public static <T> Sensor<T> of(String name, Supplier<T> data) {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(data, "data");
        return new Sensor<>() {
            @Override
            public T getData() {
                return data.get();
            }

            @Override
            public String getName() {
                return name;
            }

            @Override
            public String toString() {
                return "Sensor[" + name + "]";
            }
        };
    }
}
