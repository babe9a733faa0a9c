package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.stats.Statistics;
import org.junit.jupiter.api.Test;

class IntervalsTest {

    @Test
    void aCountsIntervalNeverLeavesTheRangeOfItsValuesWhereTheTIntervalGoesBelowZero() {
        double[] perSeed = {0, 2, 96.2}; // counts: a t interval of these reaches far below 0
        assertTrue(Statistics.meanCi(perSeed).low() < 0);
        Statistics.Estimate e = Intervals.bootstrapMean(perSeed);
        assertEquals(Statistics.mean(perSeed), e.value(), 1e-12);
        assertTrue(e.low() >= 0 && e.high() <= 96.2 && e.low() <= e.value() && e.value() <= e.high(), e.toString());
        assertEquals(e, Intervals.bootstrapMean(perSeed), "seeded: the same every time");
        assertTrue(Double.isNaN(Intervals.bootstrapMean(new double[] {3}).low()), "no interval from one seed");
    }

    @Test
    void aSharesWilsonIntervalStaysInsideZeroAndOne() {
        Statistics.Estimate none = Intervals.wilson(0, 9);
        assertEquals(0, none.value());
        assertEquals(0, none.low(), 1e-12);
        assertTrue(none.high() > 0.25 && none.high() < 0.35, none.toString()); // 0.299 for 0 of 9
        Statistics.Estimate all = Intervals.wilson(9, 9);
        assertEquals(1, all.high(), 1e-12);
        Statistics.Estimate half = Intervals.wilson(5, 10);
        assertEquals(0.5, half.value());
        assertEquals(0.2366, half.low(), 1e-3);
        assertEquals(0.7634, half.high(), 1e-3);
        assertTrue(Double.isNaN(Intervals.wilson(0, 0).value()));
    }
}
