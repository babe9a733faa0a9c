package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.SplittableRandom;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The dedicated sensing path must read what dyn4j's {@code World.raycastClosest} reads within 1e-9 m
 * (segments and circles in closed form agree to rounding; polygons go through dyn4j's own GJK, so
 * they agree bit for bit). 2000 random placements of every robot per scene, each robot sensing
 * with both paths: 376 000 readings in the static scene, 2.2 million in the crowded one. Poses are
 * drawn anywhere in the scene's bounds — also overlapping obstacles, touching walls and outside the
 * arena — so rays start inside shapes, graze corners and run along walls.
 */
class SensingEquivalenceTest {

    private static final int POSES = 2000;

    /** The static arena with five more robots: many rays end on robots, which dyn4j casts with GJK. */
    private static Scene crowded() {
        String json = """
                {"name": "crowded", "walls": [{"from": [-3, -3], "to": [3, -3]}, {"from": [3, -3], "to": [3, 3]},
                   {"from": [3, 3], "to": [-3, 3]}, {"from": [-3, 3], "to": [-3, -3]}],
                 "obstacles": [{"type": "box", "pose": [1, 1, 0.4], "size": [0.6, 0.3]},
                   {"type": "cylinder", "pose": [-1, 1], "radius": 0.3},
                   {"type": "polygon", "pose": [0, -1.5, 0.2], "vertices": [[0, 0], [0.6, 0.1], [0.3, 0.5]]}],
                 "robots": [{"name": "a", "controller": "attentive"},
                   {"name": "b1", "controller": "braitenberg"}, {"name": "b2", "controller": "braitenberg"},
                   {"name": "b3", "controller": "braitenberg"}, {"name": "b4", "controller": "braitenberg"},
                   {"name": "b5", "controller": "braitenberg"}],
                 "startRegions": [{"min": [-2.7, -2.7], "max": [2.7, 2.7]}]}
                """;
        return new SceneLoader().parse(json, "crowded.json");
    }

    @ParameterizedTest
    @ValueSource(strings = {"static", "dynamic", "validation", "crowded"})
    void cachedSensingEqualsDyn4jRaycastClosestAtRandomPoses(String name) {
        Scene scene = name.equals("crowded") ? crowded() : new SceneLoader().loadStandard(name);
        PioneerWorld world = new PioneerWorld(scene, PioneerModel.P3DX, SensingMode.CACHED, 1L);
        RangeSensing fast = world.sensing();
        RangeSensing ref = world.referenceSensing();
        double[] b = scene.bounds();
        SplittableRandom rng = new SplittableRandom(name.hashCode());
        double[] s1 = new double[8];
        double[] s2 = new double[8];
        double[] l1 = new double[180];
        double[] l2 = new double[180];
        double worst = 0;
        int compared = 0;
        int hits = 0;
        for (int k = 0; k < POSES; k++) {
            // Move every robot: the moving bodies must be seen where they are now.
            for (Pioneer p : world.robots()) {
                double x = b[0] - 0.5 + rng.nextDouble() * (b[2] - b[0] + 1.0);
                double y = b[1] - 0.5 + rng.nextDouble() * (b[3] - b[1] + 1.0);
                double yaw = -Math.PI + rng.nextDouble() * 2 * Math.PI;
                if (k % 10 == 0) {
                    yaw = Math.PI / 2 * rng.nextInt(4); // axis-aligned: rays parallel to walls
                }
                world.place(p, new Pose(x, y, yaw));
            }
            for (Pioneer p : world.robots()) {
                fast.sense(p, s1, l1);
                ref.sense(p, s2, l2);
                for (int i = 0; i < 8; i++) {
                    worst = Math.max(worst, Math.abs(s1[i] - s2[i]));
                    assertEquals(s2[i], s1[i], 1e-9, () -> name + " sonar mismatch at " + p.pose());
                    hits += s2[i] < 1.0 ? 1 : 0;
                }
                for (int i = 0; i < 180; i++) {
                    worst = Math.max(worst, Math.abs(l1[i] - l2[i]));
                    assertEquals(l2[i], l1[i], 1e-9, () -> name + " laser mismatch at " + p.pose());
                    hits += l2[i] < 10.0 ? 1 : 0;
                }
                compared += 188;
            }
        }
        assertTrue(hits > compared / 2, "most rays should hit something: " + hits + " of " + compared);
        assertTrue(worst <= 1e-12, "closed-form segments and circles should agree to rounding, worst " + worst);
    }

    @org.junit.jupiter.api.Test
    void theCullingsFastAtan2IsWithinItsSlack() {
        double worst = 0;
        for (int i = 0; i < 100_000; i++) {
            double a = -Math.PI + 2 * Math.PI * i / 100_000.0;
            for (double r : new double[] {1e-3, 1, 7}) {
                double x = r * Math.cos(a);
                double y = r * Math.sin(a);
                worst = Math.max(worst, Math.abs(CachedRaycastSensing.fastAtan2(y, x) - Math.atan2(y, x)));
            }
        }
        assertTrue(worst < CachedRaycastSensing.ANGLE_SLACK / 10, "fastAtan2 error " + worst);
    }
}
