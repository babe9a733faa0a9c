package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.RobotRole;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** The second robot's Braitenberg controller (SPEC §3, the V-REP Pioneer demo). */
class BraitenbergTest {

    private final BraitenbergController c = BraitenbergController.V_REP;

    @Test
    void detectionFallsLinearlyFromTwentyToFiftyCentimetres() {
        assertEquals(1.0, c.detect(0.1));
        assertEquals(1.0, c.detect(0.2));
        assertEquals(0.5, c.detect(0.35), 1e-12); // 1 − (0.35 − 0.2)/0.3
        assertEquals(0.0, c.detect(0.5));
        assertEquals(0.0, c.detect(1.0));
    }

    @Test
    void wheelSpeedsAreCruiseSpeedPlusWeightedDetections() {
        double[] w = new double[2];
        c.wheels(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, w);
        assertEquals(2.0, w[0]);
        assertEquals(2.0, w[1]);
        // Sonar 3 (+10°) at 0.35 m: detect 0.5; vL = 2 − 0.8·0.5 = 1.6, vR = 2 − 1.0·0.5 = 1.5: turns right, away.
        c.wheels(new double[] {1, 1, 1, 0.35, 1, 1, 1, 1}, w);
        assertEquals(1.6, w[0], 1e-12);
        assertEquals(1.5, w[1], 1e-12);
        // Everything at 0.1 m: vL = 2 − 7.2, vR = 2 − 7.2: backs off.
        c.wheels(new double[] {0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1}, w);
        assertEquals(-5.2, w[0], 1e-12);
        assertEquals(-5.2, w[1], 1e-12);
    }

    @Test
    void itTurnsAwayFromAWallItApproachesObliquely() {
        // Facing a wall 0.8 m ahead at 30° incidence (wall on its left front).
        PioneerWorld w = TestScenes.world(TestScenes.parse("""
                {"name": "t", "walls": [{"from": [1.2, -10], "to": [1.2, 10]}],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [-5, 0, 0]},
                            {"name": "b", "controller": "braitenberg", "pose": [0, 0, 0.5236]}]}
                """));
        Pioneer b = w.robots().get(1);
        for (int i = 0; i < 300; i++) {
            w.step();
        }
        assertFalse(w.hasTouched(b));
        assertTrue(Math.cos(b.pose().yaw()) < 0.2, "after 30 s it heads away from the wall: " + b.pose());
    }

    /** Two minutes of simulated time (1200 cycles) in the dynamic scene; runs in well under a second. */
    @ParameterizedTest
    @ValueSource(longs = {0, 1, 2, 3})
    void itAvoidsWallsObstaclesAndTheOtherRobotForTwoMinutes(long seed) {
        PioneerWorld w = new PioneerWorld(new SceneLoader().loadStandard("dynamic"), PioneerModel.P3DX,
                SensingMode.CACHED, seed);
        Pioneer b = w.robots().get(1);
        assertEquals(RobotRole.BRAITENBERG, b.role());
        double path = 0;
        double nearest = 1.0;
        Pose prev = b.pose();
        for (int i = 0; i < 1200; i++) {
            w.step();
            Pose p = b.pose();
            path += Math.hypot(p.x() - prev.x(), p.y() - prev.y());
            prev = p;
            for (double v : b.sonar()) {
                nearest = Math.min(nearest, v);
            }
        }
        assertEquals(120_000, w.timeMs());
        assertFalse(w.hasTouched(b), "the Braitenberg robot touched something");
        assertTrue(nearest < 0.5, "it met obstacles and had to avoid them: nearest " + nearest);
        // Cruise is r·v0 = 0.195 m/s, 23.4 m in 2 min; avoiding costs some, getting stuck would cost it all.
        assertTrue(path > 10, "it kept moving: " + path + " m");
    }
}
