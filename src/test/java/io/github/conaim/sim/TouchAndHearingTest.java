package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.Schedule;
import io.github.conaim.sim.scene.SoundSource;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Bumper ring and microphones against hand-worked geometry. */
class TouchAndHearingTest {

    private static final double HL = 0.455 / 2;
    private static final double HW = 0.381 / 2;

    // ---------------------------------------------------------------- bumper geometry

    @Test
    void segmentCentresRunClockwiseFromTheRearLeft() {
        BumperRing ring = new BumperRing(8);
        double[] expectedDeg = {157.5, 112.5, 67.5, 22.5, -22.5, -67.5, -112.5, -157.5};
        for (int k = 0; k < 8; k++) {
            assertEquals(Math.toRadians(expectedDeg[k]), ring.centreBearing(k), 1e-12);
            assertEquals(k, ring.segmentOf(ring.centreBearing(k)));
        }
        assertEquals(4, ring.segmentOf(0.0), "segments are (centre - 22.5°, centre + 22.5°]: the heading is segment 4's");
        assertEquals(3, ring.segmentOf(1e-9));
        assertEquals(0, ring.segmentOf(Math.PI));
        assertEquals(7, ring.segmentOf(-Math.PI + 1e-9));
        assertEquals(3, ring.segmentOf(Math.toRadians(45.0)));
        assertEquals(2, ring.segmentOf(Math.toRadians(45.0) + 1e-9));
        assertEquals(1, ring.segmentOf(Math.toRadians(100.0) + 2 * Math.PI), "bearings are wrapped");
        // a contact point on the left side, seen from a robot at (1, 2) facing +y: world bearing 180° = robot +90°
        assertEquals(2, ring.segmentOf(0.0, 2.0 + 0.01, 1.0, 2.0, Math.PI / 2), "point straight ahead-left of +y heading");
    }

    @Test
    void backingIntoAWallTouchesTheTwoRearSegmentsOnly() {
        // (driving forwards, the front sonars end the episode before the body touches.) The rear face meets a wall
        // behind at its corners, bearings ±(180° - atan(0.1905/0.2275)) = ±140.1°: segments 0 and 7
        PioneerWorld w = TestScenes.world(TestScenes.with(TestScenes.wallAtX(-0.6), "[]", new Pose(0, 0, 0)));
        w.attentive().setWheels(-4, -4);
        BumperReading r = null;
        for (int i = 0; i < 30 && !w.isCollided(); i++) {
            w.step();
            r = w.bumperReading();
        }
        assertTrue(w.isCollided(), "the robot reaches the wall");
        assertTrue(w.collisionCause().startsWith("body touched wall"), w.collisionCause());
        boolean[] expected = {true, false, false, false, false, false, false, true};
        assertArrayEquals(expected, r.inContact());
        assertEquals(w.timeMs(), r.timeMs());
        for (int k = 0; k < 8; k++) {
            if (expected[k]) {
                assertTrue(r.lastContactMs(k) > w.timeMs() - 100 && r.lastContactMs(k) <= w.timeMs(),
                        "contact time within the last cycle, got " + r.lastContactMs(k));
            } else {
                assertEquals(BumperReading.NEVER, r.lastContactMs(k));
            }
        }
    }

    private static Scene pokeScene(double bearingDeg, double yaw) {
        return TestScenes.parse("""
                {"name": "poke", "walls": [],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [0.5, -0.3, %s]}],
                 "touches": [{"name": "finger", "radius": 0.02, "speed": 0.25, "startGap": 0.05,
                              "bearingsDeg": [%s], "order": "cycle",
                              "schedule": {"startMs": 200, "durationMs": 1000}}]}
                """.formatted(yaw, bearingDeg));
    }

    @Test
    void aTouchAtSegmentKsBearingTriggersSegmentKOnlyAndIsNotACollision() {
        BumperRing ring = new BumperRing(8);
        for (int k = 0; k < 8; k++) {
            double yaw = 0.7;
            PioneerWorld w = TestScenes.world(pokeScene(Math.toDegrees(ring.centreBearing(k)), yaw));
            long[] first = new long[8];
            java.util.Arrays.fill(first, BumperReading.NEVER);
            boolean[] ever = new boolean[8];
            for (int i = 0; i < 15; i++) {
                w.step();
                boolean[] c = w.bumperReading().inContact();
                for (int j = 0; j < 8; j++) {
                    ever[j] |= c[j];
                }
            }
            boolean[] expected = new boolean[8];
            expected[k] = true;
            assertArrayEquals(expected, ever, "bearing of segment " + k);
            assertFalse(w.isCollided(), "a touch is not a collision: " + w.collisionCause());
            List<StimulusEvent> ev = w.stimulusEvents();
            assertEquals(1, ev.size(), "one touch logged");
            StimulusEvent e = ev.get(0);
            assertEquals(StimulusEvent.Kind.TOUCH, e.kind());
            // the finger starts 0.05 m out at 0.25 m/s from t = 200 ms: contact after ~200 ms of travel
            assertTrue(e.timeMs() >= 350 && e.timeMs() <= 450, "touch time " + e.timeMs());
            // the disc (r = 0.02) comes in along the bearing and first meets the face it points at, at the foot of
            // the perpendicular from its centre: on a side face (D cos β, ±hw) with D = (hw + r)/|sin β|, on the
            // front or rear face (±hl, D sin β) with D = (hl + r)/|cos β|
            double beta = ring.centreBearing(k);
            double c = Math.cos(beta);
            double sn = Math.sin(beta);
            boolean side = HW / Math.abs(sn) < HL / Math.abs(c);
            double lx = side ? (HW + 0.02) / Math.abs(sn) * c : Math.signum(c) * HL;
            double ly = side ? Math.signum(sn) * HW : (HL + 0.02) / Math.abs(c) * sn;
            double ex = 0.5 + Math.cos(yaw) * lx - Math.sin(yaw) * ly;
            double ey = -0.3 + Math.sin(yaw) * lx + Math.cos(yaw) * ly;
            assertEquals(ex, e.x(), 3e-3, "contact x, segment " + k);
            assertEquals(ey, e.y(), 3e-3, "contact y, segment " + k);
            // the robot is back to untouched flags once the finger has withdrawn
            assertFalse(w.bumperReading().inContact(k));
            assertEquals(e.timeMs(), w.bumperReading().lastContactMs(k), 25.0);
        }
    }

    @Test
    void randomBearingsDependOnTheSeedOnly() {
        Scene s = TestScenes.parse("""
                {"name": "poke", "walls": [],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [0, 0, 0]}],
                 "touches": [{"bearingsDeg": [22.5, -22.5, 112.5, -112.5], "order": "random",
                              "schedule": {"startMs": 0, "durationMs": 600, "periodMs": 1000}}]}
                """);
        List<StimulusEvent> a = run(s, 7);
        List<StimulusEvent> b = run(s, 7);
        assertEquals(a, b);
        assertEquals(5, a.size(), "one touch per second for 5 s");
    }

    private static List<StimulusEvent> run(Scene s, long seed) {
        PioneerWorld w = new PioneerWorld(s, PioneerModel.P3DX, SensingMode.CACHED, seed);
        for (int i = 0; i < 50; i++) {
            w.step();
        }
        return w.stimulusEvents();
    }

    // ---------------------------------------------------------------- microphones

    private static Scene soundScene(double sx, double sy, double yaw) {
        return TestScenes.parse("""
                {"name": "beep", "walls": [],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [0, 0, %s]}],
                 "sounds": [{"name": "beeper", "position": [%s, %s], "level": 1.0,
                             "schedule": {"startMs": 300, "durationMs": 200, "periodMs": 1000}}]}
                """.formatted(yaw, sx, sy));
    }

    @Test
    void aSourceToTheLeftIsLouderOnTheLeftAndShadowedOnTheRight() {
        // source at (0, 1), robot facing +x: left mic (0, 0.2) at 0.8 m; right mic (0, -0.2) at 1.2 m behind the body
        PioneerWorld w = TestScenes.world(soundScene(0, 1, 0));
        assertArrayEquals(new double[] {0, 0}, w.microphoneReadings(), "silent before the first beep");
        w.step();
        w.step();
        assertArrayEquals(new double[] {0, 0}, w.microphoneReadings(), "t = 200 ms: silent");
        w.step();
        assertEquals(300, w.timeMs());
        assertArrayEquals(new double[] {1 / 0.64, 0.5 / 1.44}, w.microphoneReadings(), 1e-12);
        w.step();
        assertArrayEquals(new double[] {1 / 0.64, 0.5 / 1.44}, w.microphoneReadings(), 1e-12);
        w.step();
        assertArrayEquals(new double[] {0, 0}, w.microphoneReadings(), "t = 500 ms: the 200 ms beep is over");
        List<StimulusEvent> ev = w.stimulusEvents();
        assertEquals(1, ev.size());
        assertEquals(new StimulusEvent(StimulusEvent.Kind.SOUND, 300, 0, 1, "sound source $.sounds[0] \"beeper\""),
                ev.get(0));
    }

    @Test
    void turningTheRobotSwapsTheEars() {
        // robot facing +y, source at (1, 0): on the robot's right at 1 m
        PioneerWorld w = TestScenes.world(soundScene(1, 0, Math.PI / 2));
        for (int i = 0; i < 3; i++) {
            w.step();
        }
        assertArrayEquals(new double[] {0.5 / 1.44, 1 / 0.64}, w.microphoneReadings(), 1e-12);
    }

    @Test
    void aSourceStraightAheadIsHeardEquallyAndBothEarsAreShadowed() {
        // source (2, 0); each mic at sqrt(4 + 0.04) m; the segment to (0, ±0.2) enters the body at x = 0.2275, |y| = 0.177
        MicrophonePair m = MicrophonePair.P3DX;
        SoundSource s = new SoundSource("", 2, 0, 1.0, new Schedule(0, 100, 0, 0));
        double[] i = m.hear(new Pose(0, 0, 0), List.of(s), 50);
        assertEquals(0.5 / 4.04, i[0], 1e-12);
        assertEquals(i[0], i[1], 0.0);
        assertArrayEquals(new double[] {0, 0}, m.hear(new Pose(0, 0, 0), List.of(s), 100), "after the beep");
    }

    @Test
    void intensityFallsWithTheInverseSquareDownToTheFloorDistance() {
        MicrophonePair m = MicrophonePair.P3DX;
        Schedule on = new Schedule(0, 1000, 0, 0);
        // 3 m to the left of the left mic: 1/9; level 2 doubles it
        double[] far = m.hear(new Pose(0, 0, 0), List.of(new SoundSource("", 0, 3.2, 2.0, on)), 0);
        assertEquals(2.0 / 9.0, far[0], 1e-12);
        // 0.05 m from the left mic: the floor 0.1 m applies, 1/0.01
        double[] near = m.hear(new Pose(0, 0, 0), List.of(new SoundSource("", 0, 0.25, 1.0, on)), 0);
        assertEquals(100.0, near[0], 1e-9);
        // two sources add
        double[] both = m.hear(new Pose(0, 0, 0), List.of(new SoundSource("", 0, 3.2, 2.0, on),
                new SoundSource("", 0, 0.25, 1.0, on)), 0);
        assertEquals(far[0] + near[0], both[0], 1e-12);
    }

    @Test
    void noSoundSourcesMeansSilence() {
        PioneerWorld w = TestScenes.world(TestScenes.with("[]", "[]", new Pose(0, 0, 0)));
        w.step();
        assertArrayEquals(new double[] {0, 0}, w.microphoneReadings());
        assertArrayEquals(new boolean[8], w.bumperReading().inContact());
        assertTrue(w.stimulusEvents().isEmpty());
    }

    // ---------------------------------------------------------------- moving objects

    @Test
    void anOrbitingObjectIsWhereItsClosedFormSaysAndTheLaserSeesIt() {
        // disc r = 0.05 on a circle of radius 1 around the robot, starting ahead, 0.5 rad/s counter-clockwise
        Scene s = TestScenes.parse("""
                {"name": "orbit", "walls": [],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [0, 0, 0]}],
                 "movers": [{"name": "ball", "radius": 0.05,
                             "path": {"type": "orbit", "centre": [0, 0], "radius": 1.0, "startAngle": 0,
                                      "angularSpeed": 0.5}}]}
                """);
        for (SensingMode mode : SensingMode.values()) {
            PioneerWorld w = new PioneerWorld(s, PioneerModel.P3DX, mode, 0);
            double[] laser = w.laserReadings();
            assertEquals(0.95, Math.min(laser[89], laser[90]), 1e-3, mode + ": the ball straight ahead at t = 0");
            for (int i = 0; i < 10; i++) {
                w.step();
            }
            double a = 0.5 * 1.0; // rad after 1 s
            double[] p = w.moverPositions().get(0);
            assertEquals(Math.cos(a), p[0], 1e-12);
            assertEquals(Math.sin(a), p[1], 1e-12);
            // the laser ray nearest to bearing 0.5 rad = 28.6°: ray i at 90 − (i + 0.5) → i = 61
            assertEquals(0.95, w.laserReadings()[61], 2e-3, mode + ": the laser follows the ball");
            assertFalse(w.isCollided());
        }
    }

    @Test
    void aLinePathGoesBackAndForth() {
        io.github.conaim.sim.scene.MovingObject.Line l = new io.github.conaim.sim.scene.MovingObject.Line(0, 0, 2, 0,
                0.5);
        assertArrayEquals(new double[] {1, 0}, l.position(2.0), 1e-12);
        assertArrayEquals(new double[] {2, 0}, l.position(4.0), 1e-12);
        assertArrayEquals(new double[] {1.5, 0}, l.position(5.0), 1e-12);
        assertArrayEquals(new double[] {-0.5, 0}, l.velocity(5.0), 1e-12);
        assertArrayEquals(new double[] {0, 0}, l.position(8.0), 1e-12);
    }
}
