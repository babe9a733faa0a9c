package io.github.conaim.robot;

/**
 * One sensor of a body, read by the mind through {@link OutsideCommunication} (thesis §6.5).
 *
 * @param <T> the reading's type, e.g. {@code double[]} for range sensors
 */
public interface Sensor<T> {

    /** @return the latest reading; range sensors return a fresh array the caller may keep */
    T getData();

    /** @return a stable name, e.g. {@code "sonar"} */
    String getName();
}
