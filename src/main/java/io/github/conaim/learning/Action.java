package io.github.conaim.learning;

/**
 * An action the learner can choose: the Q table's columns are an {@link ActionSet} of them, and a
 * behaviour codelet in {@code io.github.conaim.behavior} turns each into wheel speeds.
 *
 * <p>The thesis's six actions (§7.4–7.5, SPEC §6) are built in as {@link ThesisAction}; the
 * constants below name them. A new action is any implementation with a name unique within its
 * set, for example an enum of one's own:
 *
 * <pre>{@code
 * enum Manoeuvre implements Action {
 *     U_TURN;
 *     public Motion motion() { return Motion.TURN; }
 * }
 * ActionSet actions = ActionSet.of(Action.MOVE_FORWARD, Manoeuvre.U_TURN, Action.DO_NOTHING);
 * }</pre>
 *
 * and its behaviour is given to the agent's builder ({@code agent.LearningAgent.Builder#behaviour}).
 * Implementations must be immutable; the learner compares them with {@link Object#equals}.
 */
public interface Action {

    /** Both wheels forward. */
    Action MOVE_FORWARD = ThesisAction.MOVE_FORWARD;
    /** Turn left: left wheel stopped, right wheel forward. */
    Action TURN_LEFT = ThesisAction.TURN_LEFT;
    /** Turn right: right wheel stopped, left wheel forward. */
    Action TURN_RIGHT = ThesisAction.TURN_RIGHT;
    /** Both wheels stopped. */
    Action DO_NOTHING = ThesisAction.DO_NOTHING;
    /** Rotate in place until facing the sonar direction of the attentional winner. */
    Action ROTATE_TOWARDS_WINNER = ThesisAction.ROTATE_TOWARDS_WINNER;
    /** Rotate in place until facing away from the sonar direction of the attentional winner. */
    Action ROTATE_AWAY_FROM_WINNER = ThesisAction.ROTATE_AWAY_FROM_WINNER;

    /** How eq. 7.3's rewards ({@link ActionRewards}) class an action. */
    enum Motion {
        /** Driving ahead: rewarded like move forward. */
        FORWARD,
        /** Turning or rotating: rewarded like a turn. */
        TURN,
        /** Standing still: rewarded like do nothing. */
        STILL
    }

    /**
     * @return the action's name, unique within an action set: it labels the action in results,
     *         in checkpoints and in CST's tie order ({@link CstOptions.TieOrder#NAME_HASH})
     */
    String name();

    /** @return how {@link ActionRewards} rewards the action */
    Motion motion();

    /** @return whether this is a turn or a rotation, rewarded 0.5 by eq. 7.3 */
    default boolean isTurn() {
        return motion() == Motion.TURN;
    }

    /** @return whether the action needs the attentional winner */
    default boolean needsWinner() {
        return false;
    }
}
