package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Eq. 7.1 and Fig. 7.5 by hand: levels [0,.2) [.2,.4) [.4,.6) [.6,.8) [.8,1] → 0..4, E = Σ N_i 5^i. */
class StateDiscretiserTest {

    private static final StateDiscretiser SALIENCE = new StateDiscretiser(StateMode.SALIENCE);
    private static final StateDiscretiser SONAR = new StateDiscretiser(StateMode.SONAR);
    private static final StateDiscretiser BOTH = new StateDiscretiser(StateMode.SALIENCE_SONAR);

    @Test
    void stateCounts() {
        assertEquals(390_625, SALIENCE.stateCount());
        assertEquals(390_625, SONAR.stateCount());
        assertEquals(1_953_125, BOTH.stateCount());
    }

    /**
     * s = 0,1,2,3,4,5,6,10: min 0, max 10, n = 0, .1, .2, .3, .4, .5, .6, 1 → N = 0,0,1,1,2,2,3,4
     * (0.2, 0.4, 0.6 on boundaries go up; n = 1 clamps to τ−1 = 4):
     * E = 1·25 + 1·125 + 2·625 + 2·3125 + 3·15625 + 4·78125 = 367025.
     */
    @Test
    void salienceByHandWithBoundariesAndTheTopClamp() {
        double[] s = {0, 1, 2, 3, 4, 5, 6, 10};
        assertEquals(367_025, SALIENCE.encode(s, null));
    }

    @Test
    void salienceIsMinMaxNormalised() {
        // the same shape shifted and scaled: 7 + 0.5·s
        double[] s = {7, 7.5, 8, 8.5, 9, 9.5, 10, 12};
        assertEquals(367_025, SALIENCE.encode(s, null));
        // the least significant digit is index 0: only s[0] at the top → N_0 = 4, E = 4
        assertEquals(4, SALIENCE.encode(new double[] {1, 0, 0, 0, 0, 0, 0, 0}, null));
        // only s[7] at the top → 4·5^7 = 312500
        assertEquals(312_500, SALIENCE.encode(new double[] {0, 0, 0, 0, 0, 0, 0, 3}, null));
        // every digit 4 except the minimum at index 0: 4·(5+25+…+78125) = 4·97655 = 390620
        assertEquals(390_620, SALIENCE.encode(new double[] {-1, 2, 2, 2, 2, 2, 2, 2}, null));
    }

    @Test
    void flatSalienceIsStateZero() {
        assertEquals(0, SALIENCE.encode(new double[] {0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3}, null));
        assertEquals(0, SALIENCE.encode(new double[8], null));
    }

    /**
     * n = 1.0, .95, .8, .2, .19999, .4, 0, .5 → N = 4, 4, 4, 1, 0, 2, 0, 2:
     * E = 4 + 4·5 + 4·25 + 1·125 + 2·3125 + 2·78125 = 162749. No min–max here.
     */
    @Test
    void sonarByHand() {
        double[] n = {1.0, 0.95, 0.8, 0.2, 0.19999, 0.4, 0.0, 0.5};
        assertEquals(162_749, SONAR.encode(null, n));
        // all readings at the same value are not flattened to 0 as salience would be
        assertEquals(390_624, SONAR.encode(null, new double[] {1, 1, 1, 1, 1, 1, 1, 1}));
    }

    @Test
    void sonarReadingsOutsideTheRangeAreClamped() {
        double[] n = {1.3, -0.01, 0, 0, 0, 0, 0, 0};
        assertEquals(4, SONAR.encode(null, n));
    }

    /**
     * Salience as above (367025) plus the 9th digit: central sonars 2..5 read .5, .3, .51, .1 →
     * three are ≤ 0.5 → E = 367025 + 3·5^8 = 367025 + 1171875 = 1538900.
     */
    @Test
    void salienceAndSonarByHand() {
        double[] s = {0, 1, 2, 3, 4, 5, 6, 10};
        double[] n = {0.0, 0.0, 0.5, 0.3, 0.51, 0.1, 0.0, 0.0}; // sonars 0, 1, 6, 7 do not count
        assertEquals(1_538_900, BOTH.encode(s, n));
        assertEquals(367_025, BOTH.encode(s, new double[] {0, 0, 1, 1, 1, 1, 0, 0}));
        assertEquals(367_025 + 4 * 390_625, BOTH.encode(s, new double[] {1, 1, 0, 0, 0, 0, 1, 1}));
        assertTrue(367_025 + 4 * 390_625 < BOTH.stateCount());
    }

    @Test
    void otherTauAndLambda() {
        // τ = 3, λ = 0.5: n = 0 → 0, 0.5 → 1, 1 → 2 (clamped from 2), 0.49 → 0
        StateDiscretiser d = new StateDiscretiser(StateMode.SONAR, 3, 0.5);
        assertEquals(6561, d.stateCount());
        double[] n = {0, 0.5, 1, 0.49, 0, 0, 0, 0};
        assertEquals(1 * 3 + 2 * 9, d.encode(null, n));
        // λ = 0.1 with τ = 5: everything from 0.4 up is level 4
        StateDiscretiser wide = new StateDiscretiser(StateMode.SONAR, 5, 0.1);
        assertEquals(4 + 4 * 5 + 3 * 25, wide.encode(null, new double[] {0.4, 0.9, 0.3, 0, 0, 0, 0, 0}));
    }

    @Test
    void invalidInputsNameTheValue() {
        double[] s = {0, 1, 2, 3, Double.NaN, 5, 6, 7};
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SALIENCE.encode(s, null));
        assertTrue(e.getMessage().contains("salience[4] is NaN"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> SONAR.encode(null, new double[] {0, 0, Double.POSITIVE_INFINITY, 0, 0, 0, 0, 0}));
        assertTrue(e.getMessage().contains("sonar[2]"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> SALIENCE.encode(new double[7], null));
        assertTrue(e.getMessage().contains("7 values, expected 8"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> BOTH.encode(new double[8], null));
        assertTrue(e.getMessage().contains("sonar"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiser(StateMode.SALIENCE, 1, 0.2));
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiser(StateMode.SALIENCE, 5, 0));
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiser(StateMode.SALIENCE, 5, Double.NaN));
        // the sonar digit counts 0..4, which τ = 4 cannot hold
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiser(StateMode.SALIENCE_SONAR, 4, 0.25));
        // 20^8 overflows an int
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiser(StateMode.SALIENCE, 20, 0.05));
    }
}
