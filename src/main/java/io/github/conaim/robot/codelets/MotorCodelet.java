package io.github.conaim.robot.codelets;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.DifferentialDrive;

/**
 * The thesis's Motor codelet (§6.5, §7.4): applies the wheel command held by its input memory to
 * the robot's wheels. The input is usually the {@code WheelsContainer} (a {@code MemoryContainer}
 * whose {@code getI()} is the MAX-evaluation behaviour's command); its information is a
 * {@code double[] {left, right}} in rad/s (the motors clamp to their limit). While the input holds
 * nothing the wheels keep their last command. Insert it in the {@code MOTOR} phase.
 */
public final class MotorCodelet extends Codelet {

    /** Default input memory name. */
    public static final String INPUT = "WHEELS";

    private final Motor left;
    private final Motor right;
    private final String inputName;
    private Memory input;

    /** @param body the robot's outside communication */
    public MotorCodelet(DifferentialDrive body) {
        this(body, INPUT);
    }

    /**
     * @param body      the robot's outside communication
     * @param inputName the input memory's name
     */
    public MotorCodelet(DifferentialDrive body, String inputName) {
        this.left = body.getLeftWheel();
        this.right = body.getRightWheel();
        this.inputName = java.util.Objects.requireNonNull(inputName, "inputName");
        setName("MotorCodelet");
    }

    /** @throws IllegalStateException if no input memory has the expected name */
    @Override
    public void accessMemoryObjects() {
        if (input == null) {
            input = requireInput(inputName);
        }
    }

    /** The motor codelet always runs: nothing to compute. */
    @Override
    public void calculateActivation() {
        // always active
    }

    /** @throws IllegalStateException if the input holds something other than two wheel speeds */
    @Override
    public void proc() {
        Object info = input.getI();
        if (info == null) {
            return;
        }
        if (!(info instanceof double[] w) || w.length != 2) {
            throw new IllegalStateException(getName() + ": memory \"" + inputName
                    + "\" must hold double[] {left, right}, got " + describe(info));
        }
        left.setSpeed(w[0]);
        right.setSpeed(w[1]);
    }

    private static String describe(Object o) {
        if (o instanceof double[] d) {
            return "double[" + d.length + "]";
        }
        return o.getClass().getSimpleName() + " " + o;
    }
}
