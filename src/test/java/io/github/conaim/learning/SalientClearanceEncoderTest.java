package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.EnumSet;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;

/**
 * The salient-clearance encoder by hand: 8 sonars, τ = 5, λ = 0.2, central sonars 2..5, so
 * E = g + 4·d + 20·f with g the sector of the most salient direction (0 left: sonars 0–1, 1
 * ahead: 2–5, 2 right: 6–7, 3 a flat map), d that sonar's level and f the level of min s2..s5.
 */
class SalientClearanceEncoderTest {

    private static final StateEncoder.Shape PIONEER = StateEncoder.Shape.pioneer(5, 0.2);

    private record R(double[] salience, double[] sonar) implements StateEncoder.Readings {
        @Override
        public int winner() {
            return -1;
        }
    }

    private static final double[] SONAR = {1.0, 0.9, 0.75, 0.5, 0.45, 1.0, 0.3, 0.05};

    @Test
    void stateCountAndInputs() {
        StateEncoder e = StateMode.SALIENT_CLEARANCE.create(PIONEER);
        assertEquals(100, e.stateCount());
        assertEquals(100, StateMode.SALIENT_CLEARANCE.stateCount(5, 8));
        assertEquals(36, StateMode.SALIENT_CLEARANCE.stateCount(3, 8));
        assertEquals(EnumSet.of(StateEncoder.Input.SALIENCE, StateEncoder.Input.SONAR), e.inputs());
        assertTrue(StateMode.SALIENT_CLEARANCE.beyondThesis());
        assertTrue(StateMode.SALIENT_CLEARANCE.needsAttention());
        assertEquals("salient-clearance", StateMode.SALIENT_CLEARANCE.slug());
    }

    /**
     * Ahead: min(0.75, 0.5, 0.45, 1.0) = 0.45 → f = 2. Most salient sonar 7 (right), reading 0.05 → d = 0:
     * E = 2 + 0 + 40 = 42. Most salient sonar 1 (left), 0.9 → 4: 0 + 16 + 40 = 56. Sonar 3 (ahead),
     * 0.5 → 2: 1 + 8 + 40 = 49.
     */
    @Test
    void theStateIsTheSalientSectorItsClearanceAndTheClearanceAhead() {
        StateEncoder e = StateMode.SALIENT_CLEARANCE.create(PIONEER);
        assertEquals(42, e.encode(new R(new double[] {0.1, 0.2, 0.3, 0.1, 0, 0, 0.5, 0.9}, SONAR)));
        assertEquals(56, e.encode(new R(new double[] {0.1, 2.0, 0.3, 0.1, 0, 0, 0.5, 0.9}, SONAR)));
        assertEquals(49, e.encode(new R(new double[] {-1, -1, -1, 3.0, -1, -1, -1, -1}, SONAR)));
        // a tie goes to the lower index: sonars 1 and 6 at 0.8 → sonar 1, left
        assertEquals(56, e.encode(new R(new double[] {0, 0.8, 0, 0, 0, 0, 0.8, 0}, SONAR)));
        // a flat map has no direction: g = 3, d = 0; nothing ahead within reach → f = 4: 3 + 80 = 83
        assertEquals(83, e.encode(new R(new double[] {0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4},
                new double[] {1, 1, 1, 1, 1, 1, 1, 1})));
        assertEquals(3 + 40, e.encode(new R(new double[8], SONAR)));
    }

    @Test
    void everyReachableStateIsInRangeAndThereAreSeventy() {
        StateEncoder e = StateMode.SALIENT_CLEARANCE.create(PIONEER);
        Set<Integer> seen = new HashSet<>();
        double[] levels = {0.1, 0.3, 0.5, 0.7, 1.0};
        for (int top = -1; top < 8; top++) {
            for (double d : levels) {
                for (double f : levels) {
                    double[] salience = new double[8];
                    double[] sonar = {1, 1, f, f, f, f, 1, 1};
                    if (top >= 0) {
                        salience[top] = 1.0;
                        sonar[top] = top >= 2 && top <= 5 ? Math.max(d, f) : d;
                    }
                    int s = e.encode(new R(salience, sonar));
                    assertTrue(s >= 0 && s < 100, "state " + s);
                    seen.add(s);
                }
            }
        }
        // left and right 25 each, ahead the 15 with d ≥ f (the salient sonar is one of those ahead), flat 5
        assertEquals(70, seen.size());
    }

    @Test
    void missingOrShortReadingsAreNamed() {
        StateEncoder e = StateMode.SALIENT_CLEARANCE.create(PIONEER);
        IllegalArgumentException x = assertThrows(IllegalArgumentException.class,
                () -> e.encode(new R(null, SONAR)));
        assertTrue(x.getMessage().contains("salience"), x.getMessage());
        assertThrows(IllegalArgumentException.class, () -> e.encode(new R(new double[7], SONAR)));
    }
}
