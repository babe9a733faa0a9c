package io.github.conaim.robot;

/** One actuator of a body; for the Pioneer's wheels the speed is an angular speed in rad/s. */
public interface Motor {

    /**
     * Commands a speed; implementations clamp it to their limit.
     *
     * @throws IllegalArgumentException for NaN, which no limit makes a speed
     */
    void setSpeed(double speed);

    /** @return the last commanded speed after clamping */
    double getSpeed();

    /** @return a stable name, e.g. {@code "leftWheel"} */
    String getName();
}
