package io.github.conaim.behavior;

import io.github.conaim.learning.Action;
import java.util.Objects;

/** A behaviour whose wheel speeds are constant: move forward, turn left, turn right, do nothing. */
public class FixedWheelsBehaviorCodelet extends BehaviorCodelet {

    private final WheelCommand wheels;

    /**
     * @param action the action
     * @param wheels its constant wheel command
     */
    public FixedWheelsBehaviorCodelet(Action action, WheelCommand wheels) {
        super(action);
        this.wheels = Objects.requireNonNull(wheels, "wheels");
    }

    /** @return the constant command */
    public WheelCommand getWheels() {
        return wheels;
    }

    @Override
    protected WheelCommand command(boolean selected) {
        return wheels;
    }
}
