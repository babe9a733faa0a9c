package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** Same scene, seed and commands give bit-identical trajectories (SPEC §1). */
class DeterminismTest {

    private static final Scene DYNAMIC = new SceneLoader().loadStandard("dynamic");

    /**
     * Runs an episode with wheel commands drawn from {@code policySeed}, recording the raw bits of
     * every robot's pose and of the attentive robot's readings at every cycle. Collisions do not
     * stop it, so contacts are part of the record.
     */
    private static long[] episode(PioneerWorld w, long startSeed, long policySeed, int cycles) {
        w.resetRandom(startSeed);
        SplittableRandom policy = new SplittableRandom(policySeed);
        List<Long> bits = new ArrayList<>();
        for (int i = 0; i < cycles; i++) {
            if (i % 10 == 0) {
                w.attentive().setWheels(-6 + 12 * policy.nextDouble(), -6 + 12 * policy.nextDouble());
            }
            w.step();
            for (Pioneer p : w.robots()) {
                Pose q = p.pose();
                bits.add(Double.doubleToRawLongBits(q.x()));
                bits.add(Double.doubleToRawLongBits(q.y()));
                bits.add(Double.doubleToRawLongBits(q.yaw()));
            }
            for (double v : w.sonarReadings()) {
                bits.add(Double.doubleToRawLongBits(v));
            }
            for (double v : w.laserReadings()) {
                bits.add(Double.doubleToRawLongBits(v));
            }
            bits.add(w.isCollided() ? 1L : 0L);
        }
        return bits.stream().mapToLong(Long::longValue).toArray();
    }

    private static PioneerWorld fresh() {
        return new PioneerWorld(DYNAMIC, PioneerModel.P3DX, SensingMode.CACHED, 0);
    }

    @Test
    void twoRunsWithTheSameSeedAreBitIdentical() {
        long[] a = episode(fresh(), 11, 5, 600);
        long[] b = episode(fresh(), 11, 5, 600);
        assertArrayEquals(a, b);
    }

    @Test
    void anEarlierEpisodeDoesNotChangeALaterOne() {
        PioneerWorld used = fresh();
        episode(used, 3, 4, 400); // contacts, warm starts, broad-phase churn...
        long[] after = episode(used, 11, 5, 300);
        long[] clean = episode(fresh(), 11, 5, 300);
        assertArrayEquals(clean, after);
    }

    @Test
    void differentSeedsGiveDifferentRuns() {
        long[] a = episode(fresh(), 11, 5, 50);
        long[] b = episode(fresh(), 12, 5, 50);
        assertFalse(java.util.Arrays.equals(a, b));
    }

    @Test
    void theEpisodesDoCollideSoContactsAreCovered() {
        PioneerWorld w = fresh();
        int collided = 0;
        for (long s = 0; s < 5; s++) {
            episode(w, s, s, 300);
            collided += w.isCollided() ? 1 : 0;
        }
        assertTrue(collided > 0, "random driving for 30 s should hit something in some episode");
    }
}
