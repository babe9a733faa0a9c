package io.github.conaim.behavior;

import io.github.conaim.learning.Action;

/** Turn right: left wheel 2, right wheel 0 rad/s (SPEC §6 [resolution]). */
public class TurnRightCodelet extends FixedWheelsBehaviorCodelet {

    /** The default command. */
    public static final WheelCommand DEFAULT = new WheelCommand(2.0, 0.0);

    /** With the default command. */
    public TurnRightCodelet() {
        this(DEFAULT);
    }

    /** @param wheels another constant command */
    public TurnRightCodelet(WheelCommand wheels) {
        super(Action.TURN_RIGHT, wheels);
    }
}
