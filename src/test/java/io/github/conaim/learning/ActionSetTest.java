package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class ActionSetTest {

    @Test
    void experimentsHaveTheActionsOfSpecSection7() {
        List<Action> nonAttentive = List.of(Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT, Action.DO_NOTHING);
        List<Action> towards = List.of(Action.MOVE_FORWARD, Action.ROTATE_TOWARDS_WINNER, Action.DO_NOTHING);
        List<Action> away = List.of(Action.MOVE_FORWARD, Action.ROTATE_AWAY_FROM_WINNER, Action.DO_NOTHING);
        assertEquals(nonAttentive, ActionSet.forExperiment("EXP01").asList());
        assertEquals(nonAttentive, ActionSet.forExperiment("exp04").asList());
        assertEquals(towards, ActionSet.forExperiment("EXP02").asList());
        assertEquals(towards, ActionSet.forExperiment("EXP05").asList());
        assertEquals(away, ActionSet.forExperiment("EXP03").asList());
        assertEquals(away, ActionSet.forExperiment("EXP06").asList());
        assertSame(ActionSet.GO_TO_SALIENCE, ActionSet.forExperiment("EXP02"));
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
    void badSetsAndUnknownExperiments() {
        assertThrows(IllegalArgumentException.class, () -> ActionSet.of());
        assertThrows(IllegalArgumentException.class, () -> ActionSet.of(Action.DO_NOTHING, Action.DO_NOTHING));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ActionSet.forExperiment("EXP07"));
        assertTrue(e.getMessage().contains("EXP07"));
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
