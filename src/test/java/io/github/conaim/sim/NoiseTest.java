package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;

/** Optional seeded Gaussian sensor noise, off by default (SPEC §3). */
class NoiseTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");

    @Test
    void noiseIsOffByDefault() {
        PioneerWorld w = new PioneerWorld(STATIC);
        w.reset(new Pose(0, 0, 0), 1);
        assertArrayEquals(w.attentive().laser(), w.laserReadings());
        assertArrayEquals(w.attentive().sonar(), w.sonarReadings());
    }

    @Test
    void noiseHasTheConfiguredSpreadAndIsSeeded() {
        double sigma = 0.05;
        Scene noisy = STATIC.withWorld(STATIC.world().withNoise(0.01, sigma));
        PioneerWorld w = new PioneerWorld(noisy, PioneerModel.P3DX, SensingMode.CACHED, 0);
        w.reset(new Pose(0, 0, 0), 42);
        // The robot stands still: the true readings stay put, only noise changes. From the centre
        // every laser ray hits between 1 and 4 m, far from the clamps at 0 and 10 m.
        double sum = 0;
        double sumSq = 0;
        int n = 0;
        for (int c = 0; c < 50; c++) {
            double[] truth = w.attentive().laser();
            double[] read = w.laserReadings();
            for (int i = 0; i < 180; i++) {
                double e = read[i] - truth[i];
                sum += e;
                sumSq += e * e;
                n++;
            }
            w.step();
        }
        double mean = sum / n;
        double std = Math.sqrt(sumSq / n - mean * mean);
        assertEquals(0.0, mean, 4 * sigma / Math.sqrt(n)); // 9000 draws: |mean| < 2.1e-3
        assertEquals(sigma, std, 0.05 * sigma);
        // Same seed, same noise; another seed, other noise.
        PioneerWorld twin = new PioneerWorld(noisy, PioneerModel.P3DX, SensingMode.CACHED, 0);
        twin.reset(new Pose(0, 0, 0), 42);
        PioneerWorld other = new PioneerWorld(noisy, PioneerModel.P3DX, SensingMode.CACHED, 0);
        other.reset(new Pose(0, 0, 0), 43);
        w.reset(new Pose(0, 0, 0), 42);
        assertArrayEquals(w.laserReadings(), twin.laserReadings());
        assertArrayEquals(w.sonarReadings(), twin.sonarReadings());
        assertFalse(java.util.Arrays.equals(w.laserReadings(), other.laserReadings()));
    }

    @Test
    void noisyReadingsStayWithinTheSensorRange() {
        Scene noisy = STATIC.withWorld(STATIC.world().withNoise(0.5, 5.0));
        PioneerWorld w = new PioneerWorld(noisy, PioneerModel.P3DX, SensingMode.CACHED, 3);
        for (int c = 0; c < 20; c++) {
            for (double v : w.sonarReadings()) {
                assertTrue(v >= 0 && v <= 1.0, "sonar " + v);
            }
            for (double v : w.laserReadings()) {
                assertTrue(v >= 0 && v <= 10.0, "laser " + v);
            }
            w.step();
        }
    }
}
