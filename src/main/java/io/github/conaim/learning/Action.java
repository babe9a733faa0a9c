package io.github.conaim.learning;

/**
 * The attentive robot's actions (thesis §7.4–7.5, SPEC §6). Each has a behaviour codelet in
 * {@code io.github.conaim.behavior} that turns it into wheel speeds.
 */
public enum Action {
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

    /** @return whether this is a turn or a rotation, rewarded 0.5 by eq. 7.3 */
    public boolean isTurn() {
        return this == TURN_LEFT || this == TURN_RIGHT || this == ROTATE_TOWARDS_WINNER
                || this == ROTATE_AWAY_FROM_WINNER;
    }

    /** @return whether the action needs the attentional winner */
    public boolean needsWinner() {
        return this == ROTATE_TOWARDS_WINNER || this == ROTATE_AWAY_FROM_WINNER;
    }
}
