package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.EnumSet;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;

/**
 * The attentional encoders by hand: 8 sonars, τ = 5, λ = 0.2; the focus digit w is the winner
 * (8 for none), the clearance ahead c the level of the smallest of sonars 2..5, and the detail d
 * the winner's own sonar level or salience level: E = w + 9c (+ 45d).
 */
class FocusEncoderTest {

    private static final StateEncoder.Shape PIONEER = StateEncoder.Shape.pioneer(5, 0.2);

    private record R(double[] salience, double[] sonar, int winner) implements StateEncoder.Readings {
    }

    private static final double[] SONAR = {1.0, 0.9, 0.75, 0.5, 0.45, 1.0, 0.3, 0.05};
    private static final double[] SALIENCE = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.3};

    @Test
    void stateCountsOfTheBuiltInModes() {
        assertEquals(45, StateMode.FOCUS.create(PIONEER).stateCount());
        assertEquals(225, StateMode.FOCUS_WINNER_CLEARANCE.create(PIONEER).stateCount());
        assertEquals(225, StateMode.FOCUS_SALIENCE.create(PIONEER).stateCount());
        assertEquals(45, StateMode.FOCUS.stateCount(5, 8));
        assertEquals(390_625, StateMode.SONAR.stateCount(5, 8));
        assertEquals(1_953_125, StateMode.SALIENCE_SONAR.stateCount(5, 8));
        assertEquals(Long.MAX_VALUE, StateMode.SONAR.stateCount(1000, 8));
    }

    /** Nearest central reading 0.45 (sonar 4) → c = 2; winner 6 → E = 6 + 9·2 = 24. */
    @Test
    void focusCrossesTheWinnerWithTheClearanceAhead() {
        StateEncoder e = StateMode.FOCUS.create(PIONEER);
        assertEquals(24, e.encode(new R(null, SONAR, 6)));
        assertEquals(8 + 18, e.encode(new R(null, SONAR, -1))); // no winner: w = 8
        double[] clear = {1, 1, 1, 1, 1, 1, 1, 1};
        assertEquals(3 + 9 * 4, e.encode(new R(null, clear, 3))); // 1.0 clamps to level 4
        double[] touching = {1, 1, 0, 1, 1, 1, 1, 1};
        assertEquals(0, e.encode(new R(null, touching, 0)));
        double[] boundary = {1, 1, 0.6, 1, 1, 1, 1, 1}; // 0.6 belongs to level 3
        assertEquals(27, e.encode(new R(null, boundary, 0)));
    }

    /** Winner 6 reads 0.3 → d = 1: E = 24 + 45 = 69; winner 7 reads 0.05 → d = 0: E = 7 + 18 = 25. */
    @Test
    void winnerClearanceAddsTheWinnersOwnLevel() {
        StateEncoder e = StateMode.FOCUS_WINNER_CLEARANCE.create(PIONEER);
        assertEquals(69, e.encode(new R(null, SONAR, 6)));
        assertEquals(25, e.encode(new R(null, SONAR, 7)));
        assertEquals(26, e.encode(new R(null, SONAR, -1))); // no winner: d = 0
    }

    /** Winner 6 has salience 0.7 → d = 3: E = 24 + 135 = 159; winner 7 at 1.3 clamps to d = 4: 25 + 180. */
    @Test
    void winnerSalienceAddsTheWinnersSalienceLevel() {
        StateEncoder e = StateMode.FOCUS_SALIENCE.create(PIONEER);
        assertEquals(159, e.encode(new R(SALIENCE, SONAR, 6)));
        assertEquals(205, e.encode(new R(SALIENCE, SONAR, 7)));
        double[] negative = SALIENCE.clone();
        negative[6] = -0.7;
        assertEquals(24, e.encode(new R(negative, SONAR, 6))); // negative salience: level 0
        assertEquals(EnumSet.of(StateEncoder.Input.WINNER, StateEncoder.Input.SONAR, StateEncoder.Input.SALIENCE),
                e.inputs());
    }

    /** Every reading within [0, 1] and every winner gives a state below the count, and all states occur. */
    @Test
    void statesCoverTheRangeExactly() {
        for (StateMode m : new StateMode[] {StateMode.FOCUS, StateMode.FOCUS_WINNER_CLEARANCE, StateMode.FOCUS_SALIENCE}) {
            StateEncoder e = m.create(PIONEER);
            Set<Integer> seen = new HashSet<>();
            double[] levels = {0.0, 0.2, 0.4, 0.6, 0.8};
            for (int w = -1; w < 8; w++) {
                for (double ahead : levels) {
                    for (double own : levels) {
                        double[] sonar = {1, 1, ahead, 1, 1, 1, 1, 1};
                        double[] sal = new double[8];
                        if (w >= 0) {
                            if (w < 2 || w > 5 || w == 2) {
                                sonar[w] = w == 2 ? ahead : own;
                            }
                            sal[w] = own;
                        }
                        int s = e.encode(new R(sal, sonar, w));
                        assertTrue(s >= 0 && s < e.stateCount(), m + ": " + s);
                        seen.add(s);
                    }
                }
            }
            if (m == StateMode.FOCUS) {
                assertEquals(45, seen.size());
            }
        }
    }

    /** A body with 5 range sensors: central sensors 1..3, 6 focus values: 30 states. */
    @Test
    void otherSensorCounts() {
        StateEncoder e = StateMode.FOCUS.create(new StateEncoder.Shape(5, 5, 0.2, StateDiscretiser.SalienceScaling.MIN_MAX));
        assertEquals(30, e.stateCount());
        assertEquals(2 + 6 * 1, e.encode(new R(null, new double[] {0.0, 0.9, 0.25, 0.7, 0.0}, 2)));
    }

    @Test
    void badReadingsAreRefusedByName() {
        StateEncoder e = StateMode.FOCUS_SALIENCE.create(PIONEER);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> e.encode(new R(SALIENCE, new double[7], 1)))
                .getMessage().contains("sonar has 7 values, expected 8"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> e.encode(new R(null, SONAR, 1)))
                .getMessage().contains("salience"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> e.encode(new R(SALIENCE, SONAR, 8)))
                .getMessage().contains("winner 8"));
        double[] nan = SONAR.clone();
        nan[3] = Double.NaN;
        assertTrue(assertThrows(IllegalArgumentException.class, () -> e.encode(new R(SALIENCE, nan, 1)))
                .getMessage().contains("sonar[3] is NaN"));
    }

    @Test
    void thesisModesAreNotBeyondAndTheOthersAre() {
        assertFalse(StateMode.SALIENCE.beyondThesis());
        assertFalse(StateMode.SONAR.beyondThesis());
        assertFalse(StateMode.SALIENCE_SONAR.beyondThesis());
        assertTrue(StateMode.FOCUS.beyondThesis());
        assertFalse(StateMode.SONAR.needsAttention());
        assertTrue(StateMode.FOCUS.needsAttention());
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiser(StateMode.FOCUS));
    }

    /** The thesis's modes built through the factory are the discretiser of eq. 7.1. */
    @Test
    void thesisModesBuildTheDiscretiser() {
        StateEncoder e = StateMode.SALIENCE.create(PIONEER);
        assertTrue(e instanceof StateDiscretiser);
        assertEquals(367_025, e.encode(new R(new double[] {0, 1, 2, 3, 4, 5, 6, 10}, null, -1)));
        StateEncoder abs = StateMode.SALIENCE.create(new StateEncoder.Shape(8, 5, 0.2,
                StateDiscretiser.SalienceScaling.ABSOLUTE));
        assertEquals(StateDiscretiser.SalienceScaling.ABSOLUTE, ((StateDiscretiser) abs).salienceScaling());
    }
}
