package io.github.conaim.learning;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/**
 * An ordered set of actions: the Q table's action index i is {@link #get(int) get(i)}.
 * The experiments' sets (SPEC §7) are constants.
 */
public final class ActionSet {

    /** EXP01 and EXP04 (eq. 7.2): forward, turn left, turn right, do nothing. */
    public static final ActionSet NON_ATTENTIVE = of(Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT,
            Action.DO_NOTHING);
    /** EXP02 and EXP05, go to salience: forward, rotate towards the winner, do nothing. */
    public static final ActionSet GO_TO_SALIENCE = of(Action.MOVE_FORWARD, Action.ROTATE_TOWARDS_WINNER,
            Action.DO_NOTHING);
    /** EXP03 and EXP06, keep away: forward, rotate away from the winner, do nothing. */
    public static final ActionSet KEEP_AWAY = of(Action.MOVE_FORWARD, Action.ROTATE_AWAY_FROM_WINNER,
            Action.DO_NOTHING);

    private final Action[] actions;

    private ActionSet(Action[] actions) {
        this.actions = actions;
    }

    /**
     * @param actions distinct actions with distinct names, at least one, in Q-table order
     * @return the set
     * @throws IllegalArgumentException if empty, with a repeated action or a repeated name
     */
    public static ActionSet of(Action... actions) {
        Objects.requireNonNull(actions, "actions");
        if (actions.length == 0) {
            throw new IllegalArgumentException("an action set needs at least one action");
        }
        Set<String> names = new HashSet<>();
        for (Action a : actions) {
            Objects.requireNonNull(a, "action");
            String name = Objects.requireNonNull(a.name(), "action name");
            if (!names.add(name)) {
                throw new IllegalArgumentException("action " + name + " appears twice");
            }
            Objects.requireNonNull(a.motion(), "motion of action " + name);
        }
        return new ActionSet(actions.clone());
    }

    /**
     * @param actions distinct actions with distinct names, at least one, in Q-table order
     * @return the set
     * @throws IllegalArgumentException if empty, with a repeated action or a repeated name
     */
    public static ActionSet of(List<? extends Action> actions) {
        return of(Objects.requireNonNull(actions, "actions").toArray(new Action[0]));
    }

    /** @return the number of actions */
    public int size() {
        return actions.length;
    }

    /** @return the action at Q-table index {@code index} */
    public Action get(int index) {
        if (index < 0 || index >= actions.length) {
            throw new IndexOutOfBoundsException("action index " + index + " outside [0, " + actions.length + ")");
        }
        return actions[index];
    }

    /** @return the Q-table index of {@code action}, or −1 if it is not in the set */
    public int indexOf(Action action) {
        for (int i = 0; i < actions.length; i++) {
            if (actions[i].equals(action)) {
                return i;
            }
        }
        return -1;
    }

    /** @return the Q-table index of the action named {@code name}, or −1 if the set has none */
    public int indexOf(String name) {
        for (int i = 0; i < actions.length; i++) {
            if (actions[i].name().equals(name)) {
                return i;
            }
        }
        return -1;
    }

    /** @return whether the set has {@code action} */
    public boolean contains(Action action) {
        return indexOf(action) >= 0;
    }

    /** @return the actions in Q-table order */
    public List<Action> asList() {
        return List.of(actions);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ActionSet && java.util.Arrays.equals(actions, ((ActionSet) o).actions);
    }

    @Override
    public int hashCode() {
        return java.util.Arrays.hashCode(actions);
    }

    @Override
    public String toString() {
        return new ArrayList<>(asList()).toString();
    }
}
