package io.github.conaim.experiment.validation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.Winner;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import io.github.conaim.robot.Pose;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The validation's measures on a six-cycle trace worked out by hand. */
class ValidationMetricsTest {

    private static final int[] WINNER = {-1, 2, 2, 5, 5, 2};
    private static final int[] ROBOT = {-1, 2, 3, 5, -1, 2};
    /** M[2] after each cycle; every other index stays 1. */
    private static final double[] M2 = {1, 1, 1, 1.5, 0.5, 0.8};
    /** pre 100 ms, excitation 100 ms, inhibition 200 ms: the course lasts 400 ms = 4 cycles. */
    private static final IorParameters IOR = new IorParameters(100, 100, 200, 10, 100, 0.5);

    private static ValidationMetrics metrics() {
        double[] initialM = {1, 1, 1.1, 1, 1, 1, 1, 1};
        List<ValidationSample> trace = new ArrayList<>();
        double[] previousM = initialM;
        for (int k = 0; k < 6; k++) {
            double[] c = new double[8];
            Arrays.fill(c, 1.0);
            double[] m = new double[8];
            Arrays.fill(m, 1.0);
            m[2] = M2[k];
            double[] l = previousM.clone(); // L = C ⊙ M(t−1) with C = 1
            if (k == 2) {
                l[0] += 0.25; // one wrong product
            }
            double[][] maps = {c, c, c, l, m};
            if (k == 4) {
                maps[MapKind.DIRECTION.ordinal()] = null; // one cycle misses a map
            }
            trace.add(new ValidationSample(100L * k, maps, WINNER[k], false, new Pose(0, 0, 0), 0, 1, ROBOT[k]));
            previousM = m;
        }
        List<Winner> recorded = List.of(new Winner(2, 100, Winner.Origin.EXOGENOUS),
                new Winner(5, 300, Winner.Origin.EXOGENOUS), new Winner(2, 500, Winner.Origin.EXOGENOUS));
        return ValidationMetrics.of(trace, recorded, initialM, IOR, 100);
    }

    @Test
    void winnersSwitchesAndDistribution() {
        ValidationMetrics m = metrics();
        assertEquals(6, m.cycles());
        assertEquals(5, m.cyclesWithWinner());
        assertEquals(2, m.switches()); // 2 -> 5 and 5 -> 2; the cycle without a winner is skipped
        assertArrayEquals(new int[] {0, 0, 3, 0, 0, 2, 0, 0}, m.winnerCycles());
        assertArrayEquals(new int[] {0, 0, 2, 0, 0, 1, 0, 0}, m.recordedPerIndex());
        assertEquals(2, m.distinctIndices());
        assertEquals(0.6, m.seconds(), 1e-12);
        assertEquals(2 / 0.01, m.switchesPerMinute(), 1e-9);
        assertEquals(5 * 0.1 / 3, m.meanDwellSeconds(), 1e-12);
        assertEquals(3, m.recordedWinners());
    }

    @Test
    void pointingAtTheRobotAgainstChance() {
        ValidationMetrics m = metrics();
        assertEquals(4, m.robotInViewCycles());
        assertEquals(4, m.winnerAndRobotCycles()); // cycles 1, 2, 3, 5
        assertEquals(3, m.winnerAtRobotCycles()); // 1, 3, 5; cycle 2 has winner 2 and the robot at 3
        assertEquals(0.75, m.atRobotShare(), 1e-15);
        assertEquals(2, m.staticWinnerCycles());
        // winners 2,2,5,2 and robot at 2,3,5,2: (3/4)(2/4) + (1/4)(1/4) = 7/16
        assertEquals(7.0 / 16, m.chanceAtRobot(), 1e-15);
        assertEquals(3, m.recordedAtRobot());
    }

    @Test
    void attentionalCourseAroundWinners() {
        ValidationMetrics m = metrics();
        // only the winner at 100 ms has its whole course (to 500 ms) inside the run
        assertEquals(1, m.courseWinners());
        assertArrayEquals(new double[] {1, 1, 1.5, 0.5, 0.8}, m.courseMean(), 1e-15);
        assertEquals(1.0, m.preMean(), 1e-15); // Δ = 0
        assertEquals(1.5, m.excitationPeak(), 1e-15); // Δ in [100, 200]
        assertEquals(0.5, m.inhibitionTrough(), 1e-15); // Δ in (200, 400]
        // M[2] < 1 at 400 ms (Δ 300) and 500 ms (Δ 400) for the winner of 100 ms
        assertEquals(2, m.inhibitedCycles());
    }

    @Test
    void designMetrics() {
        ValidationMetrics m = metrics();
        assertEquals(0.8, m.cyclesWithAllMapsFraction(), 1e-15); // cycles 1..5, cycle 4 lacks F1
        assertEquals(0.25, m.salienceProductErrorMax(), 1e-15);
        assertEquals(0.1, m.initialDeviationMax(), 1e-12);
        assertEquals(List.of(ValidationMetrics.METRIC_ALL_MAPS, ValidationMetrics.METRIC_PRODUCT_ERROR,
                ValidationMetrics.METRIC_INITIAL_M, ValidationMetrics.METRIC_DISTINCT, ValidationMetrics.METRIC_INHIBITED),
                List.copyOf(m.designMetrics().keySet()));
        assertEquals(2.0, m.designMetrics().get(ValidationMetrics.METRIC_DISTINCT));
        assertEquals(2.0, m.designMetrics().get(ValidationMetrics.METRIC_INHIBITED));
    }
}
