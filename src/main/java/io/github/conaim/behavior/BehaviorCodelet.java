package io.github.conaim.behavior;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.LearnerCodelet;
import java.util.Objects;

/**
 * A behavioural codelet (thesis §7.4, Fig. 7.3): every cycle it computes its wheel speeds,
 * whatever the learner chose, and writes them into its own slot of the {@link WheelsContainer}
 * with evaluation 1 when the learner's current action (the {@value LearnerCodelet#ACTION_MEMORY}
 * input) is its {@link #getAction() action}, 0 otherwise. Run it in the BEHAVIOR phase.
 *
 * <p>Inputs: {@value LearnerCodelet#ACTION_MEMORY}; output: {@value WheelsContainer#NAME} (a
 * {@link MemoryContainer}). Subclasses may bind more inputs in {@link #accessMoreMemoryObjects()}.
 */
public abstract class BehaviorCodelet extends Codelet {

    private final Action action;
    private Memory actionMemory;
    private MemoryContainer wheels;

    /** @param action the learner's action this behaviour carries out */
    protected BehaviorCodelet(Action action) {
        this.action = Objects.requireNonNull(action, "action");
        setName(action.name());
    }

    /** @return the action this behaviour carries out */
    public Action getAction() {
        return action;
    }

    @Override
    public final void accessMemoryObjects() {
        actionMemory = requireInput(LearnerCodelet.ACTION_MEMORY);
        wheels = requireOutput(WheelsContainer.NAME, MemoryContainer.class);
        accessMoreMemoryObjects();
    }

    /** Binds a subclass's further memories; called at the end of {@link #accessMemoryObjects()}. */
    protected void accessMoreMemoryObjects() {
    }

    @Override
    public void calculateActivation() {
        // Runs every cycle: the default activation 0 meets the default threshold 0.
    }

    @Override
    public void proc() {
        boolean selected = action.equals(actionMemory.getI());
        WheelCommand c = command(selected);
        wheels.setI(c, selected ? 1.0 : 0.0, action.name());
    }

    /**
     * @param selected whether the learner's current action is this behaviour's
     * @return this cycle's wheel command
     */
    protected abstract WheelCommand command(boolean selected);
}
