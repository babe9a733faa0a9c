package io.github.conaim.robot;

/** A body's capability: two independently driven wheels. */
public interface DifferentialDrive {

    /** @return the left wheel, angular speed in rad/s */
    Motor getLeftWheel();

    /** @return the right wheel, angular speed in rad/s */
    Motor getRightWheel();
}
