package io.github.conaim.attention;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** SPEC §5's attentional course at its default times, checked against the formulas written here. */
class ExponentialInhibitionOfReturnTest {

    private static final double EPS = 1e-12;
    private final ExponentialInhibitionOfReturn ior = new ExponentialInhibitionOfReturn();

    /** k(x) = e^(−x/1000) − e^(−x/100), written independently of the implementation. */
    private static double k(double x) {
        return x > 0 ? Math.exp(-x / 1000.0) - Math.exp(-x / 100.0) : 0.0;
    }

    /** M at time t of a single winner fired at 0 at index j, over 8 indices. */
    private static double[] mapAt(long t, int j) {
        List<Winner> active = new ArrayList<>(List.of(new Winner(j, 0, Winner.Origin.EXOGENOUS)));
        double[] m = new double[8];
        AttentionalMap.compute(active, t, new ExponentialInhibitionOfReturn(), m);
        return m;
    }

    @Test
    void defaultsAreTheSpecValues() {
        IorParameters p = IorParameters.DEFAULTS;
        assertEquals(2000, p.preMs());
        assertEquals(2000, p.excitationMs());
        assertEquals(4000, p.inhibitionMs());
        assertEquals(100.0, p.tauSMs());
        assertEquals(1000.0, p.tauMMs());
        assertEquals(0.5, p.sigma());
        assertEquals(8000, p.courseMs());
        assertThrows(IllegalArgumentException.class, () -> new IorParameters(-1, 0, 0, 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new IorParameters(0, 0, 0, 0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new IorParameters(0, 0, 0, 1, 1, 0));
    }

    @Test
    void kernelIsTheDifferenceOfExponentialsAndZeroUntilItStarts() {
        assertEquals(0.0, ior.kernel(0));
        assertEquals(0.0, ior.kernel(-5));
        assertEquals(Math.exp(-0.1) - Math.exp(-1.0), ior.kernel(100), EPS);
        assertEquals(Math.exp(-2.0) - Math.exp(-20.0), ior.kernel(2000), EPS);
    }

    @Test
    void excitationPeaksNear256MsAfterPreAtAbout070() {
        // d/dx k = 0  <=>  e^(−x/τM)/τM = e^(−x/τS)/τS  <=>  x* = ln(τM/τS)·τM·τS/(τM − τS) = ln(10)·1000·100/900
        double xStar = Math.log(10) * 1000 * 100 / 900;
        assertEquals(255.84, xStar, 0.01);
        double peak = k(xStar); // = 10^(−1/9) − 10^(−10/9)
        assertEquals(Math.pow(10, -1 / 9.0) - Math.pow(10, -10 / 9.0), peak, EPS);
        assertEquals(0.70, peak, 0.005);
        long bestDelta = -1;
        double best = Double.NEGATIVE_INFINITY;
        for (long delta = 2000; delta <= 4000; delta++) {
            double a = ior.amplitude(delta);
            if (a > best) {
                best = a;
                bestDelta = delta;
            }
        }
        assertEquals(2256, bestDelta); // 255.84 rounds to 256
        assertEquals(peak, best, 1e-5);
    }

    @Test
    void aSingleWinnersCourseFollowsPreExcitationInhibitionEnd() {
        int j = 3;
        // pre: nothing until and at Δ = pre (k(0) = 0)
        assertEquals(1.0, mapAt(0, j)[j]);
        assertEquals(1.0, mapAt(1999, j)[j]);
        assertEquals(1.0, mapAt(2000, j)[j]);
        // excitation: 1 + k(Δ − 2000), up to Δ = 4000 inclusive
        assertEquals(1 + k(1), mapAt(2001, j)[j], EPS);
        assertEquals(1 + k(256), mapAt(2256, j)[j], EPS);
        assertEquals(1 + k(2000), mapAt(4000, j)[j], EPS);
        assertTrue(mapAt(4000, j)[j] > 1.13);
        // inhibition: 1 − k(Δ − 4000) for 4000 < Δ ≤ 8000
        assertEquals(1 - k(1), mapAt(4001, j)[j], EPS);
        assertEquals(1 - k(256), mapAt(4256, j)[j], EPS);
        assertTrue(mapAt(4256, j)[j] < 0.31);
        assertEquals(1 - k(4000), mapAt(8000, j)[j], EPS);
        // end: the course is over after Δ = 8000 and the winner leaves the list
        assertFalse(ior.isOver(new Winner(j, 0, Winner.Origin.EXOGENOUS), 8000));
        assertTrue(ior.isOver(new Winner(j, 0, Winner.Origin.EXOGENOUS), 8001));
        List<Winner> active = new ArrayList<>(List.of(new Winner(j, 0, Winner.Origin.EXOGENOUS)));
        double[] m = new double[8];
        AttentionalMap.compute(active, 8001, ior, m);
        assertTrue(active.isEmpty());
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, m, 0.0);
    }

    @Test
    void contributionsSpreadAsAGaussianOfSigmaHalfAnIndex() {
        int j = 3;
        double[] m = mapAt(2256, j);
        double delta = k(256);
        // exp(−d² / (2σ²)) with σ = 0.5: e^−2 at distance 1, e^−8 at 2, e^−18 at 3, e^−32 at 4
        assertEquals(Math.exp(-1 / (2 * 0.25)), Math.exp(-2), EPS);
        assertEquals(delta * Math.exp(-2), m[2] - 1, EPS);
        assertEquals(delta * Math.exp(-2), m[4] - 1, EPS);
        assertEquals(delta * Math.exp(-8), m[1] - 1, EPS);
        assertEquals(delta * Math.exp(-8), m[5] - 1, EPS);
        assertEquals(delta * Math.exp(-18), m[0] - 1, 1e-15);
        assertEquals(delta * Math.exp(-32), m[7] - 1, 1e-15);
        // inhibition spreads too, with the minus sign
        double[] inh = mapAt(4256, j);
        assertEquals(-delta * Math.exp(-2), inh[2] - 1, EPS);
        // a winner at the edge spreads only inwards
        double[] edge = mapAt(2256, 0);
        assertEquals(1 + delta, edge[0], EPS);
        assertEquals(delta * Math.exp(-2), edge[1] - 1, EPS);
        assertEquals(1.0, ior.spread(0));
        assertEquals(Math.exp(-2), ior.spread(-1), EPS);
        assertEquals(Math.exp(-2 * 100 * 100), ior.spread(100), 0.0);
    }

    @Test
    void contributionsOfSeveralWinnersAdd() {
        List<Winner> active = new ArrayList<>(List.of(
                new Winner(1, 0, Winner.Origin.EXOGENOUS), new Winner(6, 2000, Winner.Origin.EXOGENOUS)));
        double[] m = new double[8];
        AttentionalMap.compute(active, 4256, ior, m);
        // winner 1: Δ = 4256, inhibition −k(256); winner 6: Δ = 2256, excitation +k(256)
        double d = k(256);
        assertEquals(1 - d + d * Math.exp(-50), m[1], EPS);
        assertEquals(1 + d - d * Math.exp(-50), m[6], EPS);
        // index 3 is 2 from winner 1 and 3 from winner 6
        assertEquals(1 - d * Math.exp(-8) + d * Math.exp(-18), m[3], EPS);
    }
}
