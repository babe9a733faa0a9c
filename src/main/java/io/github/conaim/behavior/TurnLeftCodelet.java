package io.github.conaim.behavior;

import io.github.conaim.learning.Action;

/** Turn left: left wheel 0, right wheel 2 rad/s (SPEC §6 [resolution]). */
public class TurnLeftCodelet extends FixedWheelsBehaviorCodelet {

    /** The default command. */
    public static final WheelCommand DEFAULT = new WheelCommand(0.0, 2.0);

    /** With the default command. */
    public TurnLeftCodelet() {
        this(DEFAULT);
    }

    /** @param wheels another constant command */
    public TurnLeftCodelet(WheelCommand wheels) {
        super(Action.TURN_LEFT, wheels);
    }
}
