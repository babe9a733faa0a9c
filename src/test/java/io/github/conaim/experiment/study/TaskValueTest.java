package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.sim.PioneerModel;
import org.junit.jupiter.api.Test;

/** The analytic task check against values worked by hand (see the comments). */
class TaskValueTest {

    @Test
    void underTheSpecValuesCrashingIsOptimal() {
        // step 0.0975·4·0.1 = 0.039 m; turn (0, 2): ω = 0.0975·2/0.331 = 0.5891 rad/s, 27 cycles for 90°;
        // it pivots on the left wheel: the far front corner reaches √(0.356² + 0.2275²) = 0.4225 m, 0.195 m
        // beyond the front edge, more than the nearest level leaves (0.2 − 0.07 = 0.13 m), so the turn must
        // start at 0.33 m: 9 steps to the wall. crash = (1 − 0.9⁸)/0.1 = 5.695; avoid = 5(1 − 0.9²⁷) + 0.9²⁷·10.
        TaskValue v = TaskValue.of(ExperimentConfig.defaults(), ActionSet.NON_ATTENTIVE);
        assertEquals(0.039, v.forwardStep(), 1e-12);
        assertEquals(27, v.turnSteps());
        assertEquals(9, v.crashSteps());
        assertEquals((1 - Math.pow(0.9, 8)) / 0.1, v.crash(), 1e-9);
        assertEquals(5 * (1 - Math.pow(0.9, 27)) + Math.pow(0.9, 27) * 10, v.avoid(), 1e-9);
        assertEquals(5.0, v.spin(), 1e-12);
        assertEquals(0.0, v.still(), 1e-12);
        assertTrue(v.crash() > v.avoid());
        assertFalse(v.taskIsOptimal());
    }

    @Test
    void turningInPlaceMakesAvoidingOptimal() {
        // ±4 rad/s in place: ω = 0.0975·8/0.331 = 2.356 rad/s, 7 cycles; the corners (radius 0.2967 m) reach
        // 0.069 m beyond the front, within 0.13 m: 4 steps to the wall. crash = 1 + 0.9 + 0.81 + 0.9³·0 = 2.71.
        ExperimentConfig p = ExperimentConfig.builder().turnLeftWheels(-4, 4).turnRightWheels(4, -4).build();
        TaskValue v = TaskValue.of(p, ActionSet.NON_ATTENTIVE);
        assertEquals(7, v.turnSteps());
        assertEquals(4, v.crashSteps());
        assertEquals(2.71, v.crash(), 1e-9);
        assertEquals(5 * (1 - Math.pow(0.9, 7)) + Math.pow(0.9, 7) * 10, v.avoid(), 1e-9);
        assertTrue(v.taskIsOptimal());
    }

    @Test
    void theRotationIsTheAttentiveAgentsTurn() {
        // |ω| ≤ 2 rad/s: wheels ∓2·0.1655/0.0975 = ∓3.395 rad/s, 0.2 rad per cycle, 8 cycles for 90°.
        TaskValue v = TaskValue.of(ExperimentConfig.defaults(), ActionSet.GO_TO_SALIENCE);
        assertEquals(8, v.turnSteps());
        assertEquals(4, v.crashSteps());
        assertTrue(v.taskIsOptimal());
        // with only the wheels' limit the rotation is 7.07 rad/s: 3 cycles
        ExperimentConfig fast = ExperimentConfig.builder().rotateMaxAngularSpeed(7.07).build();
        assertEquals(3, TaskValue.of(fast, ActionSet.GO_TO_SALIENCE).turnSteps());
    }

    @Test
    void aHeavyCollisionPenaltyMakesTheSpecTurnsWorthAvoiding() {
        ExperimentConfig p = ExperimentConfig.builder().rewardCollision(-10).build();
        TaskValue v = TaskValue.of(p, ActionSet.NON_ATTENTIVE);
        assertEquals((1 - Math.pow(0.9, 8)) / 0.1 - 10 * Math.pow(0.9, 8), v.crash(), 1e-9);
        assertTrue(v.taskIsOptimal());
    }

    @Test
    void theRoomOfATurnInPlaceIsItsCornersRadius() {
        PioneerModel m = PioneerModel.P3DX;
        assertEquals(Math.hypot(0.2275, 0.1905) - 0.2275, TaskValue.room(m, -4, 4), 1e-5);
        assertEquals(Math.hypot(0.356, 0.2275) - 0.2275, TaskValue.room(m, 0, 2), 1e-5);
        assertEquals(Double.POSITIVE_INFINITY, TaskValue.room(m, 3, 3));
    }
}
