package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import org.dyn4j.dynamics.Settings;
import org.junit.jupiter.api.Test;

/** Walls stop the robot, and collisions are reported as SPEC §3 defines them. */
class CollisionTest {

    /** Half the body length: the front face's distance from the axle midpoint. */
    private static final double FRONT = 0.455 / 2;
    /** dyn4j lets bodies sink up to its linear tolerance into each other before pushing back. */
    private static final double SLOP = 2 * Settings.DEFAULT_LINEAR_TOLERANCE;

    @Test
    void aWallStopsTheRobotAndTheCollisionIsReported() {
        SimOutsideCommunication body = new SimOutsideCommunication(
                TestScenes.world(TestScenes.with(TestScenes.wallAtX(1.0), "[]", new Pose(0, 0, 0))));
        body.getLeftWheel().setSpeed(6);
        body.getRightWheel().setSpeed(6);
        double[] x = new double[31];
        for (int i = 1; i <= 30; i++) {
            body.step();
            x[i] = body.getGroundTruth().getData().x();
        }
        // Free, it would have covered 0.585 m/s · 3 s = 1.755 m; the wall holds it with its face at x = 1.
        assertEquals(1.0 - FRONT, x[30], SLOP);
        assertEquals(x[20], x[30], SLOP, "it stays stopped while still pushing");
        assertTrue(body.isCollided());
        PioneerWorld w = body.world();
        assertTrue(w.hasTouched(w.attentive()), "the body touched the wall");
        // The front sonars (0.018 m behind the face) cross 0.07 m before the body touches.
        assertTrue(w.collisionCause().startsWith("sonar"), w.collisionCause());
    }

    @Test
    void touchingWhereNoSonarLooksIsAContactCollision() {
        PioneerWorld w = TestScenes.world(TestScenes.with(TestScenes.wallAtX(-1.0), "[]", new Pose(0, 0, 0)));
        w.attentive().setWheels(-6, -6);
        for (int i = 0; i < 30 && !w.isCollided(); i++) {
            w.step();
        }
        assertTrue(w.isCollided());
        assertTrue(w.collisionCause().startsWith("body touched wall $.walls[0]"), w.collisionCause());
        assertEquals(-1.0 + FRONT, w.attentive().pose().x(), SLOP);
    }

    @Test
    void aFrontSonarBelowSevenCentimetresIsACollisionWithoutContact() {
        // Sonar 3 at x = 0.2095 looks at 10°; its nearest ray (2.5°) reads (0.26 − 0.2095)/cos 2.5° = 0.0505 m.
        PioneerWorld near = TestScenes.world(TestScenes.with(TestScenes.wallAtX(0.26), "[]", new Pose(0, 0, 0)));
        assertEquals(0.0505, near.sonarReadings()[3], 1e-4);
        assertTrue(near.isCollided(), "collision is checked at reset too");
        assertFalse(near.hasTouched(near.attentive()), "the face (x = 0.2275) does not reach x = 0.26");
        // At x = 0.30 the reading is 0.0906 m: no collision, even after standing still for a while.
        PioneerWorld clear = TestScenes.world(TestScenes.with(TestScenes.wallAtX(0.30), "[]", new Pose(0, 0, 0)));
        assertEquals(0.0906, clear.sonarReadings()[3], 1e-4);
        for (int i = 0; i < 10; i++) {
            clear.step();
        }
        assertFalse(clear.isCollided(), clear.collisionCause());
    }

    @Test
    void aResetClearsTheCollision() {
        PioneerWorld w = TestScenes.world(TestScenes.with(TestScenes.wallAtX(0.26), "[]", new Pose(0, 0, 0)));
        assertTrue(w.isCollided());
        w.reset(new Pose(-1, 0, 0), 3);
        assertFalse(w.isCollided());
        assertEquals("", w.collisionCause());
        assertEquals(0, w.timeMs());
    }
}
