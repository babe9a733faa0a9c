package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** ABSOLUTE salience levels (beyond the thesis): N_i = min(τ − 1, ⌊s_i/λ⌋), 0 below 0; τ = 5, λ = 0.2. */
class StateDiscretiserScalingTest {

    private final StateDiscretiser minMax = new StateDiscretiser(StateMode.SALIENCE);
    private final StateDiscretiser absolute = minMax.withSalienceScaling(StateDiscretiser.SalienceScaling.ABSOLUTE);

    @Test
    void defaultIsTheThesisMinMax() {
        assertEquals(StateDiscretiser.SalienceScaling.MIN_MAX, minMax.salienceScaling());
        assertEquals(StateDiscretiser.SalienceScaling.ABSOLUTE, absolute.salienceScaling());
        assertEquals(minMax.stateCount(), absolute.stateCount());
        assertThrows(NullPointerException.class, () -> minMax.withSalienceScaling(null));
    }

    /**
     * Levels 0, 0, 1, 2, 3, 4, 4 (3.0 clamped to τ − 1), 0 (−1 clamped at 0):
     * E = 1·25 + 2·125 + 3·625 + 4·3125 + 4·15625 = 77150.
     */
    @Test
    void absoluteLevelsAreTakenFromTheRawValues() {
        double[] s = {0.0, 0.1, 0.2, 0.45, 0.6, 0.85, 3.0, -1.0};
        assertEquals(77150, absolute.encode(s, null));
        // min–max over [−1, 3] gives other levels: (s + 1)/4 → 1, 1, 1, 1, 2, 2, 4, 0
        int mm = 1 + 5 + 25 + 125 + 2 * 625 + 2 * 3125 + 4 * 15625;
        assertEquals(mm, minMax.encode(s, null));
    }

    /** A flat map is state 0 under min–max, but keeps its level (0.5 → 2 everywhere) under ABSOLUTE. */
    @Test
    void flatMapKeepsItsLevel() {
        double[] s = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
        assertEquals(0, minMax.encode(s, null));
        assertEquals(2 * (390_625 - 1) / 4, absolute.encode(s, null));
        assertNotEquals(minMax.toString(), absolute.toString());
    }

    @Test
    void absoluteAlsoFeedsTheSalienceDigitsOfSalienceSonar() {
        StateDiscretiser d = new StateDiscretiser(StateMode.SALIENCE_SONAR)
                .withSalienceScaling(StateDiscretiser.SalienceScaling.ABSOLUTE);
        double[] s = {0.6, 0, 0, 0, 0, 0, 0, 0};
        double[] sonar = {1, 1, 0.4, 0.4, 1, 1, 1, 1}; // two central sonars near
        assertEquals(3 + 2 * 390_625, d.encode(s, sonar));
    }
}
