package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.WindowStatistics.Window;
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
    void windowsPoolTheSeedsEpisodes() {
        List<Window> w = AcrossSeeds.pooledWindows(List.of(new double[] {1, 2, 3, 4}, new double[] {5, 6}), 2);
        assertEquals(2, w.size());
        // window 0 pools {1, 2, 5, 6}: mean 3.5, deviations ±1.5, ±2.5
        assertEquals(0, w.get(0).first());
        assertEquals(4, w.get(0).count());
        assertEquals(3.5, w.get(0).mean(), 1e-12);
        assertEquals(Math.sqrt((2.25 + 6.25) * 2 / 4), w.get(0).std(), 1e-12);
        // window 1 only has the first seed's {3, 4}
        assertEquals(2, w.get(1).first());
        assertEquals(2, w.get(1).count());
        assertEquals(3.5, w.get(1).mean(), 1e-12);
        assertEquals(0.5, w.get(1).std(), 1e-12);
    }

    @Test
    void shortRunsGetSmallerWindows() {
        assertEquals(50, AcrossSeeds.effectiveWindow(50, 1000));
        assertEquals(50, AcrossSeeds.effectiveWindow(50, 250)); // exactly 5 windows
        assertEquals(10, AcrossSeeds.effectiveWindow(50, 100));
        assertEquals(1, AcrossSeeds.effectiveWindow(50, 7));
    }
}
