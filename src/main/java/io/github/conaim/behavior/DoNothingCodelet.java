package io.github.conaim.behavior;

import io.github.conaim.learning.Action;

/** Do nothing: both wheels stopped (SPEC §6). */
public class DoNothingCodelet extends FixedWheelsBehaviorCodelet {

    /** The default command. */
    public static final WheelCommand DEFAULT = new WheelCommand(0.0, 0.0);

    /** With the default command. */
    public DoNothingCodelet() {
        this(DEFAULT);
    }

    /** @param wheels another constant command */
    public DoNothingCodelet(WheelCommand wheels) {
        super(Action.DO_NOTHING, wheels);
    }
}
