package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class ActionSetTest {

    @Test
    void theThreeSetsAreThoseOfSpecSection7() {
        List<Action> nonAttentive = List.of(Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT, Action.DO_NOTHING);
        List<Action> towards = List.of(Action.MOVE_FORWARD, Action.ROTATE_TOWARDS_WINNER, Action.DO_NOTHING);
        List<Action> away = List.of(Action.MOVE_FORWARD, Action.ROTATE_AWAY_FROM_WINNER, Action.DO_NOTHING);
        assertEquals(nonAttentive, ActionSet.NON_ATTENTIVE.asList());
        assertEquals(towards, ActionSet.GO_TO_SALIENCE.asList());
        assertEquals(away, ActionSet.KEEP_AWAY.asList());
        assertEquals(ActionSet.of(towards), ActionSet.GO_TO_SALIENCE, "sets of the same actions are equal");
    }

    @Test
    void indicesAreTheQTableColumns() {
        ActionSet s = ActionSet.GO_TO_SALIENCE;
        assertEquals(3, s.size());
        assertEquals(1, s.indexOf(Action.ROTATE_TOWARDS_WINNER));
        assertEquals(Action.DO_NOTHING, s.get(2));
        assertEquals(-1, s.indexOf(Action.TURN_LEFT));
        assertFalse(s.contains(Action.TURN_LEFT));
        assertThrows(IndexOutOfBoundsException.class, () -> s.get(3));
    }

    @Test
    void badSets() {
        assertThrows(IllegalArgumentException.class, () -> ActionSet.of());
        assertThrows(IllegalArgumentException.class, () -> ActionSet.of(Action.DO_NOTHING, Action.DO_NOTHING));
    }

    @Test
    void turnsAndRotationsAreTurns() {
        assertTrue(Action.TURN_LEFT.isTurn());
        assertTrue(Action.ROTATE_AWAY_FROM_WINNER.isTurn());
        assertFalse(Action.MOVE_FORWARD.isTurn());
        assertFalse(Action.DO_NOTHING.isTurn());
        assertTrue(Action.ROTATE_TOWARDS_WINNER.needsWinner());
        assertFalse(Action.TURN_RIGHT.needsWinner());
    }

    /** Eq. 7.3: forward 1, turns 0.5, nothing 0; the colliding step earns the collision reward. */
    @Test
    void thesisRewards() {
        ActionRewards r = ActionRewards.thesis();
        assertEquals(1.0, r.reward(Action.MOVE_FORWARD, false));
        assertEquals(0.5, r.reward(Action.TURN_LEFT, false));
        assertEquals(0.5, r.reward(Action.TURN_RIGHT, false));
        assertEquals(0.5, r.reward(Action.ROTATE_TOWARDS_WINNER, false));
        assertEquals(0.5, r.reward(Action.ROTATE_AWAY_FROM_WINNER, false));
        assertEquals(0.0, r.reward(Action.DO_NOTHING, false));
        assertEquals(0.0, r.reward(Action.MOVE_FORWARD, true));
        assertEquals(-10.0, ActionRewards.withCollision(-10).reward(Action.TURN_LEFT, true));
        assertThrows(IllegalArgumentException.class, () -> new ActionRewards(1, Double.NaN, 0, 0));
    }
}
