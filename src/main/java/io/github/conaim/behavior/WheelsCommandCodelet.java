package io.github.conaim.behavior;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.robot.Motor;
import java.util.Objects;

/**
 * The motor side of Fig. 7.3: every cycle applies the {@link WheelsContainer}'s choice (MAX: the
 * learner's behaviour) to the left and right {@link Motor}s, for any body behind
 * {@code OutsideCommunication}. Run it in the MOTOR phase.
 *
 * <p>Input: {@value WheelsContainer#NAME}, a {@link MemoryContainer} of {@link WheelCommand}s.
 * Optional output: {@value #MOTOR_MEMORY}, which receives the command applied (the thesis's
 * Motor Memory). No behaviour claiming the cycle stops the wheels
 * ({@link WheelsContainer#chosenCommand(MemoryContainer)}).
 */
public class WheelsCommandCodelet extends Codelet {

    /** Name of the optional output memory holding the applied command. */
    public static final String MOTOR_MEMORY = "MOTOR";

    private final Motor left;
    private final Motor right;
    private MemoryContainer wheels;
    private Memory motorMemory;
    private WheelCommand lastCommand = WheelCommand.STOP;

    /**
     * @param left  the left wheel
     * @param right the right wheel
     */
    public WheelsCommandCodelet(Motor left, Motor right) {
        this.left = Objects.requireNonNull(left, "left");
        this.right = Objects.requireNonNull(right, "right");
        setName("WheelsCommand");
    }

    @Override
    public void accessMemoryObjects() {
        wheels = requireInput(WheelsContainer.NAME, MemoryContainer.class);
        motorMemory = getOutput(MOTOR_MEMORY);
    }

    @Override
    public void calculateActivation() {
        // Runs every cycle: the default activation 0 meets the default threshold 0.
    }

    @Override
    public void proc() {
        WheelCommand c = WheelsContainer.chosenCommand(wheels);
        left.setSpeed(c.left());
        right.setSpeed(c.right());
        lastCommand = c;
        if (motorMemory != null) {
            motorMemory.setI(c);
        }
    }

    /** @return the command applied in the last cycle */
    public WheelCommand getLastCommand() {
        return lastCommand;
    }
}
