package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * Sonar and laser readings against geometry worked by hand (SPEC §3 sensor table). Walls and the
 * edges of boxes are dyn4j segments and cylinders circles, which dyn4j intersects in closed form,
 * so readings must be exact to 1e-9 m. Robots are polygons, which dyn4j ray-casts with an iterative
 * GJK that stops within ~1.2e-4 m of the surface.
 */
class SensorGeometryTest {

    private static final PioneerModel M = PioneerModel.P3DX;
    /** dyn4j's GJK ray cast stops within sqrt(sqrt(machine epsilon)) ~ 1.22e-4 m of a polygon. */
    private static final double GJK = 2e-4;
    private static final double EXACT = 1e-9;

    @ParameterizedTest
    @EnumSource(SensingMode.class)
    void laserFacingAWallReadsDistanceOverCosine(SensingMode mode) {
        double d = 2.0;
        PioneerWorld w = new PioneerWorld(TestScenes.with(TestScenes.wallAtX(d), "[]", new Pose(0, 0, 0)), M, mode, 0);
        double[] laser = w.laserReadings();
        assertEquals(180, laser.length);
        for (int i = 0; i < 180; i++) {
            double heading = Math.toRadians(90 - (i + 0.5));
            double expected = Math.min(10.0, d / Math.cos(heading));
            assertEquals(expected, laser[i], 1e-9, "laser ray " + i);
        }
        // Hand values: the two central rays (±0.5°) read 2/cos(0.5°); ray 0 (89.5°) cannot reach x = 2 in 10 m.
        assertEquals(2.0000761, laser[89], 1e-6);
        assertEquals(2.0000761, laser[90], 1e-6);
        assertEquals(10.0, laser[0]);
        assertEquals(10.0, laser[179]);
    }

    @ParameterizedTest
    @EnumSource(SensingMode.class)
    void sonarFacingAWallReadsTheNearestRayOfEachCone(SensingMode mode) {
        double d = 0.5;
        PioneerWorld w = new PioneerWorld(TestScenes.with(TestScenes.wallAtX(d), "[]", new Pose(0, 0, 0)), M, mode, 0);
        double[] sonar = w.sonarReadings();
        double[] sx = M.sonarX();
        for (int s = 0; s < 8; s++) {
            double expected = 1.0;
            for (int k = 0; k < 5; k++) {
                double phi = M.sonarHeading(s) + Math.toRadians(-15 + 7.5 * k);
                if (Math.cos(phi) > 0) {
                    expected = Math.min(expected, (d - sx[s]) / Math.cos(phi));
                }
            }
            assertEquals(expected, sonar[s], 1e-9, "sonar " + s);
        }
        // Worked by hand: sonars 3/4 (±10°) nearest ray at ∓2.5°: (0.5 − 0.2095)/cos 2.5° = 0.290777;
        // sonars 2/5 (±30°) ray at ±15°: (0.5 − 0.1909)/cos 15° = 0.320004; sonar 1 (50°) ray at 35°:
        // (0.5 − 0.1557)/cos 35° = 0.420313; sonars 0/7 (±90°) see past 1 m only: 1.0.
        assertEquals(0.290777, sonar[3], 1e-6);
        assertEquals(0.290777, sonar[4], 1e-6);
        assertEquals(0.320004, sonar[2], 1e-6);
        assertEquals(0.320004, sonar[5], 1e-6);
        assertEquals(0.420313, sonar[1], 1e-6);
        assertEquals(1.0, sonar[0]);
        assertEquals(1.0, sonar[7]);
    }

    @Test
    void aCylinderOnOneSonarsAxisIsSeenByThatSonarOnly() {
        // Sonar 0 sits at (0.1067, 0.1382) looking along +y; a 5 cm cylinder 0.4 m up its axis.
        double cy = 0.1382 + 0.4 + 0.05;
        PioneerWorld w = TestScenes.world(TestScenes.with("[]",
                "[{\"type\": \"cylinder\", \"pose\": [0.1067, " + cy + "], \"radius\": 0.05}]", new Pose(0, 0, 0)));
        double[] sonar = w.sonarReadings();
        assertEquals(0.4, sonar[0], 1e-9, "the axis ray hits the nearest point of the cylinder");
        for (int s = 1; s < 8; s++) {
            assertEquals(1.0, sonar[s], "sonar " + s + " must not see it");
        }
    }

    @Test
    void aBoxOnOneSonarsAxisIsSeenByThatSonarOnly() {
        // Sonar 7 at (0.1067, −0.1382) looking along −y; a 10 cm box whose near face is 0.3 m away.
        double cy = -0.1382 - 0.3 - 0.05;
        PioneerWorld w = TestScenes.world(TestScenes.with("[]",
                "[{\"type\": \"box\", \"pose\": [0.1067, " + cy + "], \"size\": [0.1, 0.1]}]", new Pose(0, 0, 0)));
        double[] sonar = w.sonarReadings();
        assertEquals(0.3, sonar[7], EXACT);
        for (int s = 0; s < 7; s++) {
            assertEquals(1.0, sonar[s], "sonar " + s + " must not see it");
        }
    }

    @ParameterizedTest
    @EnumSource(SensingMode.class)
    void nothingInRangeReadsTheMaximumRange(SensingMode mode) {
        // Walls 12 m away: beyond both ranges.
        String walls = "[{\"from\": [12, -20], \"to\": [12, 20]}, {\"from\": [-12, -20], \"to\": [-12, 20]},"
                + " {\"from\": [-20, 12], \"to\": [20, 12]}, {\"from\": [-20, -12], \"to\": [20, -12]}]";
        PioneerWorld w = new PioneerWorld(TestScenes.with(walls, "[]", new Pose(0, 0, 0.7)), M, mode, 0);
        for (double v : w.sonarReadings()) {
            assertEquals(1.0, v);
        }
        for (double v : w.laserReadings()) {
            assertEquals(10.0, v);
        }
    }

    @Test
    void anotherRobotIsSeenWithinDyn4jsGjkTolerance() {
        // A second robot 1.5 m ahead, broadside: its near face is at x = 1.5 − 0.381/2.
        PioneerWorld w = TestScenes.world(TestScenes.parse("""
                {"name": "t", "walls": [],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [0, 0, 0]},
                            {"name": "b", "controller": "braitenberg", "pose": [1.5, 0, 1.5707963267948966]}]}
                """));
        double face = 1.5 - 0.381 / 2;
        assertEquals(face / Math.cos(Math.toRadians(0.5)), w.laserReadings()[90], GJK);
        assertEquals(10.0, w.laserReadings()[0]);
    }

    @Test
    void laserIndexZeroIsLeftmost() {
        // A cylinder 2 m to the robot's left (+y when facing +x): only the first rays see it.
        PioneerWorld w = TestScenes.world(TestScenes.with("[]",
                "[{\"type\": \"cylinder\", \"pose\": [0, 2], \"radius\": 0.3}]", new Pose(0, 0, 0)));
        double[] laser = w.laserReadings();
        // Ray 0 at 89.5°: closest approach to the centre is 2·sin(0.5°) = 0.0175 m, so it enters the
        // circle at 2·cos(0.5°) − sqrt(0.3² − 0.0175²).
        double c = Math.toRadians(0.5);
        assertEquals(2 * Math.cos(c) - Math.sqrt(0.09 - Math.pow(2 * Math.sin(c), 2)), laser[0], 1e-9);
        assertEquals(10.0, laser[179]);
        assertTrue(laser[5] < 10.0 && laser[30] == 10.0, "the cylinder subtends ±8.6° around +90°");
    }

    @Test
    void theRobotDoesNotSeeItself() {
        // Sonar and laser origins lie inside the robot's own body: with nothing else around they read max range.
        PioneerWorld w = TestScenes.world(TestScenes.with("[]", "[]", new Pose(1, 1, 1)));
        for (double v : w.laserReadings()) {
            assertEquals(10.0, v);
        }
        for (double v : w.sonarReadings()) {
            assertEquals(1.0, v);
        }
    }
}
