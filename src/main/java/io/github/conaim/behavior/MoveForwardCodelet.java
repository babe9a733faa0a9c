package io.github.conaim.behavior;

import io.github.conaim.learning.Action;

/** Move forward: both wheels at 4 rad/s (SPEC §6). */
public class MoveForwardCodelet extends FixedWheelsBehaviorCodelet {

    /** The default command. */
    public static final WheelCommand DEFAULT = new WheelCommand(4.0, 4.0);

    /** With the default command. */
    public MoveForwardCodelet() {
        this(DEFAULT);
    }

    /** @param wheels another constant command */
    public MoveForwardCodelet(WheelCommand wheels) {
        super(Action.MOVE_FORWARD, wheels);
    }
}
