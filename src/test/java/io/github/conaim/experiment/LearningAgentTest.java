package io.github.conaim.experiment;

import io.github.conaim.agent.LearningAgent;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.behavior.FixedWheelsBehaviorCodelet;
import io.github.conaim.behavior.RotateBehaviorCodelet;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.core.Codelet;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The agent's behaviours take their wheel speeds and latch from the run's parameters. */
class LearningAgentTest {

    private static Map<Action, Codelet> behaviours(Experiment e, StateMode m, ExperimentConfig p) {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard(e.scene()));
        LearningAgent agent = LearningAgent.build(p.agentSpec(new Configuration(e, m)), body, 1);
        Map<Action, Codelet> out = new HashMap<>();
        for (Codelet c : agent.mind().getSteppedOrder()) {
            if (c instanceof FixedWheelsBehaviorCodelet f) {
                out.put(f.getAction(), f);
            } else if (c instanceof RotateBehaviorCodelet r) {
                out.put(r.getAction(), r);
            }
        }
        return out;
    }

    @Test
    void theDefaultsAreTheSpecResolutions() {
        Map<Action, Codelet> b = behaviours(Experiment.EXP01, StateMode.SONAR, ExperimentConfig.defaults());
        assertEquals(new WheelCommand(4, 4), ((FixedWheelsBehaviorCodelet) b.get(Action.MOVE_FORWARD)).getWheels());
        assertEquals(new WheelCommand(0, 2), ((FixedWheelsBehaviorCodelet) b.get(Action.TURN_LEFT)).getWheels());
        assertEquals(new WheelCommand(2, 0), ((FixedWheelsBehaviorCodelet) b.get(Action.TURN_RIGHT)).getWheels());
        assertEquals(new WheelCommand(0, 0), ((FixedWheelsBehaviorCodelet) b.get(Action.DO_NOTHING)).getWheels());
        Map<Action, Codelet> r = behaviours(Experiment.EXP02, StateMode.SALIENCE, ExperimentConfig.defaults());
        assertEquals(TargetLatch.ON_SELECTION,
                ((RotateBehaviorCodelet) r.get(Action.ROTATE_TOWARDS_WINNER)).getLatch());
    }

    @Test
    void wheelSpeedsAndLatchComeFromTheParameters() {
        ExperimentConfig p = ExperimentConfig.parse("{\"forwardWheels\": [3, 3], \"turnLeftWheels\": [-2, 2],"
                + " \"turnRightWheels\": [2, -2], \"rotateLatch\": \"EVERY_CYCLE\"}", "test");
        Map<Action, Codelet> b = behaviours(Experiment.EXP01, StateMode.SONAR, p);
        assertEquals(new WheelCommand(3, 3), ((FixedWheelsBehaviorCodelet) b.get(Action.MOVE_FORWARD)).getWheels());
        assertEquals(new WheelCommand(-2, 2), ((FixedWheelsBehaviorCodelet) b.get(Action.TURN_LEFT)).getWheels());
        assertEquals(new WheelCommand(2, -2), ((FixedWheelsBehaviorCodelet) b.get(Action.TURN_RIGHT)).getWheels());
        Map<Action, Codelet> r = behaviours(Experiment.EXP03, StateMode.SALIENCE, p);
        assertEquals(TargetLatch.EVERY_CYCLE,
                ((RotateBehaviorCodelet) r.get(Action.ROTATE_AWAY_FROM_WINNER)).getLatch());
    }
}
