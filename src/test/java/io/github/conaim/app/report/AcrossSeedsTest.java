package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.app.report.AcrossSeeds.SeedWindow;
import java.util.List;
import org.junit.jupiter.api.Test;

class AcrossSeedsTest {

    @Test
    void estimateIsTheMeanAndTheSampleStd() {
        AcrossSeeds.Estimate e = AcrossSeeds.estimate(new double[] {50, 70});
        assertEquals(2, e.n());
        assertEquals(60, e.mean(), 1e-12);
        assertEquals(Math.sqrt((100 + 100) / 1.0), e.sd(), 1e-12); // n − 1 = 1
        AcrossSeeds.Estimate three = AcrossSeeds.estimate(new double[] {1, 2, 6});
        assertEquals(3, three.mean(), 1e-12);
        assertEquals(Math.sqrt((4 + 1 + 9) / 2.0), three.sd(), 1e-12);
    }

    @Test
    void oneSeedHasNoSpreadAndNoSeedNoMean() {
        AcrossSeeds.Estimate one = AcrossSeeds.estimate(new double[] {7});
        assertEquals(1, one.n());
        assertEquals(7, one.mean());
        assertTrue(Double.isNaN(one.sd()));
        assertEquals(0, AcrossSeeds.estimate(new double[] {Double.NaN}).n());
        assertTrue(Double.isNaN(AcrossSeeds.estimate(new double[0]).mean()));
    }

    @Test
    void aWindowsIntervalIsStudentTOverTheSeedsMeansNotOverThePooledEpisodes() {
        // three seeds, windows of 2 episodes: seed means in window 0 are 2, 4, 9
        List<double[]> seeds = List.of(new double[] {1, 3, 10, 10}, new double[] {4, 4, 20, 20},
                new double[] {8, 10, 30, 30});
        List<SeedWindow> w = AcrossSeeds.seedWindows(seeds, 2, Double.NEGATIVE_INFINITY);
        assertEquals(2, w.size());
        SeedWindow w0 = w.get(0);
        assertArrayEquals(new double[] {2, 4, 9}, w0.seeds(), 1e-12);
        assertEquals(3, w0.n());
        assertEquals(5, w0.mean(), 1e-12);
        // s² = ((2-5)² + (4-5)² + (9-5)²) / 2 = 13; half-width t(0.975, 2) · s / √3, t = 4.3027 (table)
        double half = 4.3027 * Math.sqrt(13) / Math.sqrt(3);
        assertEquals(5 - half, w0.low(), 1e-9);
        assertEquals(5 + half, w0.high(), 1e-9);
        assertEquals(0, w0.first());
        assertEquals(2, w0.end());
        // window 1: 10, 20, 30 → mean 20, s = 10, half = 4.3027 · 10 / √3
        SeedWindow w1 = w.get(1);
        assertEquals(20, w1.mean(), 1e-12);
        assertEquals(20 - 4.3027 * 10 / Math.sqrt(3), w1.low(), 1e-9);
        assertEquals(4, w1.end());
        // the std of the six pooled episodes of window 0 would be another number altogether
        double pooledStd = Math.sqrt((16 + 4 + 1 + 1 + 9 + 25) / 6.0);
        assertTrue(Math.abs((w0.high() - w0.low()) / 2 - pooledStd) > 1, "not the pooled spread");
    }

    @Test
    void countsAreClampedAtTheFloorAndSeedsMayEndEarly() {
        // counts 0, 0, 6 per seed: mean 2, s = √12, half = 4.3027 · √12 / √3 = 8.6054 > 2
        List<double[]> seeds = List.of(new double[] {0, 0, 1}, new double[] {0, 0}, new double[] {6, 6});
        List<SeedWindow> w = AcrossSeeds.seedWindows(seeds, 2, 0.0);
        SeedWindow w0 = w.get(0);
        assertEquals(2, w0.mean(), 1e-12);
        assertEquals(0.0, w0.low(), "the interval never goes below 0");
        assertEquals(2 + 4.3027 * Math.sqrt(12) / Math.sqrt(3), w0.high(), 1e-9);
        // window 1 holds one episode of the first seed only: its value, no interval
        SeedWindow w1 = w.get(1);
        assertEquals(1, w1.n());
        assertEquals(1, w1.mean(), 1e-12);
        assertTrue(Double.isNaN(w1.low()) && Double.isNaN(w1.high()));
        assertTrue(Double.isNaN(w1.seeds()[1]) && Double.isNaN(w1.seeds()[2]));
        assertEquals(3, w1.end(), "drawn at the episodes done: the longest seed has 3");
        // without a floor the same interval goes below 0
        assertTrue(AcrossSeeds.seedWindows(seeds, 2, Double.NEGATIVE_INFINITY).get(0).low() < 0);
        assertThrows(IllegalArgumentException.class, () -> AcrossSeeds.seedWindows(seeds, 0, 0));
    }

    @Test
    void shortRunsGetSmallerWindows() {
        assertEquals(50, AcrossSeeds.effectiveWindow(50, 1000));
        assertEquals(50, AcrossSeeds.effectiveWindow(50, 250)); // exactly 5 windows
        assertEquals(10, AcrossSeeds.effectiveWindow(50, 100));
        assertEquals(1, AcrossSeeds.effectiveWindow(50, 7));
    }
}
