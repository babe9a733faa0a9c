package io.github.conaim.behavior;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.core.Mind;
import io.github.conaim.core.MindClock;

/**
 * The WheelsContainer of thesis §7.4 and Fig. 7.3: a {@link MemoryContainer} (dynamic
 * subsumption) into which every behaviour codelet writes its {@link WheelCommand} each cycle,
 * with evaluation 1 when the learner chose its action and 0 otherwise; policy
 * {@link MemoryContainer.Policy#MAX} lets the chosen behaviour's command through.
 */
public class WheelsContainer extends MemoryContainer {

    /** The container's name, as in the thesis. */
    public static final String NAME = "WheelsContainer";

    /** @param clock the mind's clock, which timestamps the behaviours' writes */
    public WheelsContainer(MindClock clock) {
        super(NAME, clock);
        setPolicy(Policy.MAX);
    }

    /**
     * Creates a WheelsContainer on the mind's clock and registers it in the mind's raw memory.
     *
     * @return the container
     */
    public static WheelsContainer create(Mind mind) {
        WheelsContainer wc = new WheelsContainer(mind.getClock());
        mind.getRawMemory().addMemory(wc);
        return wc;
    }

    /** @return {@link #chosenCommand(MemoryContainer)} of this container */
    public WheelCommand chosenCommand() {
        return chosenCommand(this);
    }

    /**
     * The command a MAX container lets through. When no behaviour claims the cycle (the best
     * evaluation is not positive, e.g. before the learner's first action) the wheels stop, rather
     * than MAX drawing one of the tied behaviours at random.
     *
     * @param container a container of wheel commands, of any policy
     * @return the chosen command, or {@link WheelCommand#STOP}
     * @throws IllegalStateException naming the container if the chosen memory holds something else
     */
    public static WheelCommand chosenCommand(MemoryContainer container) {
        synchronized (container) { // choice and its evaluation read together
            Object info = container.getI();
            Memory chosen = container.getLast();
            Double e = chosen == null ? null : chosen.getEvaluation();
            if (info == null || e == null || !(e > 0.0)) {
                return WheelCommand.STOP;
            }
            if (!(info instanceof WheelCommand)) {
                throw new IllegalStateException("container '" + container.getName() + "': memory '" + chosen.getName()
                        + "' holds a " + info.getClass().getName() + ", not a WheelCommand");
            }
            return (WheelCommand) info;
        }
    }
}
