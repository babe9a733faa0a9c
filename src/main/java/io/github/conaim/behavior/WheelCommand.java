package io.github.conaim.behavior;

/**
 * A wheel command: the angular speeds of the left and right wheels, rad/s (SPEC §3, §6).
 *
 * @param left  left wheel speed, rad/s, finite
 * @param right right wheel speed, rad/s, finite
 */
public record WheelCommand(double left, double right) {

    /** Both wheels stopped. */
    public static final WheelCommand STOP = new WheelCommand(0.0, 0.0);

    /** @throws IllegalArgumentException if a speed is NaN or infinite */
    public WheelCommand {
        if (!Double.isFinite(left) || !Double.isFinite(right)) {
            throw new IllegalArgumentException("wheel speeds must be finite, got (" + left + ", " + right + ")");
        }
    }
}
