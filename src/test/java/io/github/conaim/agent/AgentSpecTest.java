package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateMode;
import org.junit.jupiter.api.Test;

class AgentSpecTest {

    @Test
    void theThesisSpecHasTheSpecValues() {
        AgentSpec s = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
        assertEquals(100, AgentSpec.DEFAULT_CYCLE_PERIOD_MS);
        assertEquals(new WheelCommand(4, 4), s.wheels().forward());
        assertEquals(new WheelCommand(0, 2), s.wheels().turnLeft());
        assertEquals(new WheelCommand(2, 0), s.wheels().turnRight());
        assertEquals(2.0, s.rotation().maxAngularSpeed());
        assertEquals(TargetLatch.ON_SELECTION, s.rotation().latch());
        assertEquals(new AgentSpec.Learner(LearnerSemantics.STANDARD, CstOptions.DEFAULTS, 0.5, 0.9, 5, 0.2,
                StateDiscretiser.SalienceScaling.MIN_MAX), s.learner());
        assertEquals(new AgentSpec.Rewards(1, 0.5, 0, 0), s.rewards());
    }

    @Test
    void turnsInPlaceMirrorTheWheels() {
        AgentSpec.Wheels w = AgentSpec.Wheels.THESIS.withTurnsInPlace(4);
        assertEquals(new WheelCommand(-4, 4), w.turnLeft());
        assertEquals(new WheelCommand(4, -4), w.turnRight());
        assertEquals(new WheelCommand(4, 4), w.forward());
    }

    @Test
    void impossibleAgentsAreRefused() {
        assertThrows(IllegalArgumentException.class,
                () -> AgentSpec.thesis(false, StateMode.SALIENCE, ActionSet.NON_ATTENTIVE));
        assertThrows(IllegalArgumentException.class,
                () -> AgentSpec.thesis(false, StateMode.SONAR, ActionSet.GO_TO_SALIENCE));
        AgentSpec ok = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE);
        assertThrows(NullPointerException.class, () -> AgentSpec.Learner.THESIS.withSemantics(null, CstOptions.DEFAULTS));
        assertThrows(IllegalArgumentException.class, () -> new AgentSpec.Learner(LearnerSemantics.STANDARD,
                CstOptions.DEFAULTS, 1.5, 0.9, 5, 0.2, StateDiscretiser.SalienceScaling.MIN_MAX));
        assertThrows(IllegalArgumentException.class, () -> new AgentSpec.Learner(LearnerSemantics.CST, CstOptions.DEFAULTS, 0.5, 0.9, 1, 0.2,
                StateDiscretiser.SalienceScaling.MIN_MAX));
        assertThrows(IllegalArgumentException.class, () -> new AgentSpec.Rotation(0, TargetLatch.EVERY_CYCLE));
        assertThrows(IllegalArgumentException.class, () -> new AgentSpec.Rewards(1, Double.NaN, 0, 0));
    }

    /** Eq. 7.3's four values have one type and one check: the spec's rewards hold the reward function itself. */
    @Test
    void theSpecsRewardsAreTheRewardFunctionAndANoveltyTerm() {
        assertEquals(ActionRewards.thesis(), AgentSpec.Rewards.THESIS.function());
        AgentSpec.Rewards r = new AgentSpec.Rewards(1, 0, -0.1, -50, 2);
        assertEquals(new ActionRewards(1, 0, -0.1, -50), r.actions());
        assertEquals(-50, r.function().reward(Action.MOVE_FORWARD, true));
        assertEquals(-0.1, r.function().reward(Action.DO_NOTHING, false));
        assertEquals(-10, r.withCollision(-10).collision());
        assertEquals(2, r.withCollision(-10).novelty());
        assertEquals("turn reward must be finite, got NaN", assertThrows(IllegalArgumentException.class,
                () -> new AgentSpec.Rewards(1, Double.NaN, 0, 0)).getMessage());
        assertEquals("novelty reward must be finite, got Infinity", assertThrows(IllegalArgumentException.class,
                () -> new AgentSpec.Rewards(ActionRewards.thesis(), Double.POSITIVE_INFINITY)).getMessage());
    }

    @Test
    void aBehaviourIsForOneOfTheSpecsActions() {
        AgentSpec spec = AgentSpec.thesis(false, io.github.conaim.learning.StateMode.SONAR,
                io.github.conaim.learning.ActionSet.NON_ATTENTIVE);
        BehaviourFactory f = (s, senses) -> new io.github.conaim.behavior.FixedWheelsBehaviorCodelet(
                io.github.conaim.learning.Action.MOVE_FORWARD, new io.github.conaim.behavior.WheelCommand(1, 1));
        AgentSpec with = spec.withBehaviour(io.github.conaim.learning.Action.MOVE_FORWARD, f);
        assertEquals(java.util.Set.of("MOVE_FORWARD"), with.behaviours().keySet());
        assertTrue(spec.behaviours().isEmpty(), "withBehaviour returns a copy");
        assertEquals(with.behaviours(), with.withLearner(AgentSpec.Learner.THESIS).behaviours(),
                "every copy keeps the behaviours");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> spec.withBehaviour(io.github.conaim.learning.Action.ROTATE_TOWARDS_WINNER, f));
        assertTrue(e.getMessage().contains("a behaviour is given for ROTATE_TOWARDS_WINNER"), e.getMessage());
    }
}
