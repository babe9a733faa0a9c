package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import io.github.conaim.sim.scene.StartRegion;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Random start poses: seeded, inside the start regions, collision-free, nearest laser hit ≥ 0.5 m. */
class StartPoseTest {

    @ParameterizedTest
    @ValueSource(strings = {"static", "dynamic"})
    void startPosesAreFreeInsideTheRegionsAndSeeded(String name) {
        Scene scene = new SceneLoader().loadStandard(name);
        PioneerWorld w = new PioneerWorld(scene, PioneerModel.P3DX, SensingMode.CACHED, 0);
        double[] laser = new double[180];
        Set<Long> distinct = new HashSet<>();
        int left = 0;
        for (long seed = 0; seed < 200; seed++) {
            Pose p = w.resetRandom(seed);
            assertEquals(p, w.attentive().pose());
            StartRegion r = scene.startRegions().get(0);
            assertTrue(p.x() >= r.minX() && p.x() <= r.maxX() && p.y() >= r.minY() && p.y() <= r.maxY(), p.toString());
            assertFalse(w.overlapsAnything(w.attentive()), p.toString());
            // Checked with dyn4j's own ray casts, independently of the path that drew the pose.
            w.referenceSensing().sense(w.attentive(), null, laser);
            for (double v : laser) {
                assertTrue(v >= PioneerWorld.START_CLEARANCE, "nearest laser hit " + v + " at " + p);
            }
            assertFalse(w.isCollided());
            distinct.add(Double.doubleToLongBits(p.x()));
            left += p.x() < 0 ? 1 : 0;
        }
        assertEquals(200, distinct.size());
        assertTrue(left > 60 && left < 140, "uniform over the region: " + left + " of 200 on the left half");
        Pose again = w.resetRandom(17);
        assertEquals(again, new PioneerWorld(scene, PioneerModel.P3DX, SensingMode.CACHED, 0).resetRandom(17));
        assertNotEquals(again, w.resetRandom(18));
    }

    @ParameterizedTest
    @ValueSource(strings = {"static"})
    void aStartPoseOverlappingAnObstacleIsRefused(String name) {
        PioneerWorld w = new PioneerWorld(new SceneLoader().loadStandard(name));
        // The blue box sits at (−1.7, −1.2).
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> w.reset(new Pose(-1.7, -1.2, 0), 0));
        assertTrue(e.getMessage().contains("obstacle $.obstacles[1] \"blue box\""), e.getMessage());
    }

    @org.junit.jupiter.api.Test
    void noStartPoseLiesInsideABigBox() {
        // Boxes are simulated as their outline; the overlap checks must still treat them as solid.
        Scene scene = TestScenes.parse("""
                {"name": "t", "walls": [{"from": [-3, -3], "to": [3, -3]}, {"from": [3, -3], "to": [3, 3]},
                                        {"from": [3, 3], "to": [-3, 3]}, {"from": [-3, 3], "to": [-3, -3]}],
                 "obstacles": [{"type": "box", "pose": [0, 0], "size": [3, 3]}],
                 "robots": [{"name": "a", "controller": "attentive"}],
                 "startRegions": [{"min": [-2.8, -2.8], "max": [2.8, 2.8]}]}
                """);
        PioneerWorld w = new PioneerWorld(scene, PioneerModel.P3DX, SensingMode.CACHED, 0);
        for (long seed = 0; seed < 100; seed++) {
            Pose p = w.resetRandom(seed);
            assertTrue(Math.abs(p.x()) > 1.5 || Math.abs(p.y()) > 1.5, "inside the box: " + p);
        }
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> w.reset(new Pose(0, 0, 0), 0));
        assertTrue(e.getMessage().contains("obstacle $.obstacles[0]"), e.getMessage());
    }
}
