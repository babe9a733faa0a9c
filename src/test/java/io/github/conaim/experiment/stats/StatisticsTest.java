package io.github.conaim.experiment.stats;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Statistics against values worked by hand or printed in tables. */
class StatisticsTest {

    @Test
    void tQuantilesMatchTheTables() {
        assertEquals(12.706, Statistics.t975(1), 1e-3);
        assertEquals(4.303, Statistics.t975(2), 1e-3);
        assertEquals(3.182, Statistics.t975(3), 2e-3);
        assertEquals(2.262, Statistics.t975(9), 1e-3);
        assertEquals(2.042, Statistics.t975(30), 1e-3);
        assertEquals(2.021, Statistics.t975(40), 1e-3);
        assertEquals(1.960, Statistics.t975(1e6), 1e-3);
    }

    @Test
    void aMeansIntervalIsTTimesTheStandardError() {
        // 1, 2, 3: mean 2, sd 1, se 1/√3, t(2) = 4.303 → 2 ± 2.484
        Statistics.Estimate e = Statistics.meanCi(new double[] {1, 2, 3});
        assertEquals(2, e.value(), 1e-12);
        assertEquals(4.3027 / Math.sqrt(3), e.halfWidth(), 1e-9);
        assertTrue(Double.isNaN(Statistics.meanCi(new double[] {5}).low()));
    }

    @Test
    void welchIntervalOfEqualSamples() {
        // two samples of sd 1, n 3 each: se √(2/3), df = 4, t(4) = 2.776
        Statistics.Estimate d = Statistics.differenceCi(new double[] {4, 5, 6}, new double[] {1, 2, 3});
        assertEquals(3, d.value(), 1e-12);
        assertEquals(2.776 * Math.sqrt(2.0 / 3), d.halfWidth(), 2e-3);
    }

    @Test
    void mannWhitneySeparatesDisjointSamplesAndNotEqualOnes() {
        double[] hi = {10, 11, 12, 13, 14, 15, 16, 17, 18};
        double[] lo = {1, 2, 3, 4, 5, 6, 7, 8, 9};
        // U = 81, μ = 40.5, σ² = 81·19/12 = 128.25: z = (81 − 40.5 − 0.5)/11.325 = 3.532, p ≈ 2.1e-4
        assertEquals(2.06e-4, Statistics.mannWhitneyGreater(hi, lo), 2e-5);
        assertTrue(Statistics.mannWhitneyGreater(lo, hi) > 0.999);
        assertEquals(1.0, Statistics.mannWhitneyGreater(new double[] {3, 3}, new double[] {3, 3}));
        assertThrows(IllegalArgumentException.class,
                () -> Statistics.mannWhitneyGreater(new double[] {Double.NaN}, lo));
    }

    @Test
    void mediansAndTheNormalDistribution() {
        assertEquals(2.5, Statistics.median(new double[] {4, 1, 3, 2}));
        assertEquals(3, Statistics.median(new double[] {3, 1, 3000}));
        assertEquals(0.975, Statistics.phi(1.959963985), 1e-6);
        assertEquals(0.5, Statistics.phi(0), 1e-7);
    }

    @Test
    void theBootstrapIntervalHoldsTheRatioAndIsSeeded() {
        double[] a = {8, 9, 10, 11, 12};
        double[] b = {9, 10, 10, 10, 11};
        Statistics.Estimate r = Statistics.ratioOfMeansCi(a, b, 2000, 7);
        assertEquals(1.0, r.value(), 1e-12);
        assertTrue(r.low() < 1 && r.high() > 1);
        assertEquals(r, Statistics.ratioOfMeansCi(a, b, 2000, 7));
    }
}
