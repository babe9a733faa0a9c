package io.github.conaim.learning;

/**
 * The attentive robot's six actions (thesis §7.4–7.5, SPEC §6), the built-in {@link Action}s.
 * Each has a behaviour codelet in {@code io.github.conaim.behavior} that turns it into wheel
 * speeds.
 */
public enum ThesisAction implements Action {
    /** Both wheels forward. */
    MOVE_FORWARD,
    /** Turn left: left wheel stopped, right wheel forward. */
    TURN_LEFT,
    /** Turn right: right wheel stopped, left wheel forward. */
    TURN_RIGHT,
    /** Both wheels stopped. */
    DO_NOTHING,
    /** Rotate in place until facing the sonar direction of the attentional winner. */
    ROTATE_TOWARDS_WINNER,
    /** Rotate in place until facing away from the sonar direction of the attentional winner. */
    ROTATE_AWAY_FROM_WINNER;

    @Override
    public Motion motion() {
        switch (this) {
            case MOVE_FORWARD:
                return Motion.FORWARD;
            case DO_NOTHING:
                return Motion.STILL;
            default:
                return Motion.TURN;
        }
    }

    @Override
    public boolean needsWinner() {
        return this == ROTATE_TOWARDS_WINNER || this == ROTATE_AWAY_FROM_WINNER;
    }
}
