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
 * The compact sonar encoders by hand: 8 sonars, τ = 5, λ = 0.2, central sonars 2..5. Sectors:
 * E = left + 5·ahead + 25·right with left = level(min s0, s1), ahead = level(min s2..s5), right =
 * level(min s6, s7). Nearest: E = i + 8·level(s_i) for the smallest reading s_i, and 40 when all are ≥ 1.
 */
class CompactSonarEncoderTest {

    private static final StateEncoder.Shape PIONEER = StateEncoder.Shape.pioneer(5, 0.2);

    private record R(double[] sonar) implements StateEncoder.Readings {
        @Override
        public double[] salience() {
            return null;
        }

        @Override
        public int winner() {
            return -1;
        }
    }

    private static final double[] SONAR = {1.0, 0.9, 0.75, 0.5, 0.45, 1.0, 0.3, 0.05};

    @Test
    void stateCounts() {
        assertEquals(125, StateMode.SONAR_SECTORS.create(PIONEER).stateCount());
        assertEquals(41, StateMode.SONAR_NEAREST.create(PIONEER).stateCount());
        assertEquals(125, StateMode.SONAR_SECTORS.stateCount(5, 8));
        assertEquals(8, StateMode.SONAR_SECTORS.stateCount(2, 8));
        assertEquals(25, StateMode.SONAR_NEAREST.stateCount(3, 8));
    }

    /** left min 0.9 → 4; ahead min 0.45 → 2; right min 0.05 → 0: E = 4 + 10 + 0 = 14. */
    @Test
    void sectorsAreTheClearanceLeftAheadAndRight() {
        StateEncoder e = StateMode.SONAR_SECTORS.create(PIONEER);
        assertEquals(14, e.encode(new R(SONAR)));
        assertEquals(124, e.encode(new R(new double[] {1, 1, 1, 1, 1, 1, 1, 1})));
        assertEquals(0, e.encode(new R(new double[] {0, 1, 1, 0.1, 1, 1, 1, 0.19})));
        // 0.6 is level 3 (the boundary belongs to the upper level); right 0.2 → 1: 3 + 5·4 + 25·1 = 48
        assertEquals(48, e.encode(new R(new double[] {1, 0.6, 1, 1, 1, 1, 0.2, 1})));
    }

    /** The smallest reading is sonar 7 at 0.05 → level 0: E = 7; a tie goes to the lower index. */
    @Test
    void nearestIsTheClosestSonarAndItsLevel() {
        StateEncoder e = StateMode.SONAR_NEAREST.create(PIONEER);
        assertEquals(7, e.encode(new R(SONAR)));
        assertEquals(40, e.encode(new R(new double[] {1, 1, 1, 1, 1, 1, 1, 1}))); // nothing in range
        assertEquals(2 + 8 * 4, e.encode(new R(new double[] {1, 1, 0.95, 1, 1, 1, 1, 1}))); // in range, level 4
        assertEquals(1 + 8 * 2, e.encode(new R(new double[] {1, 0.5, 0.7, 1, 1, 1, 0.5, 1}))); // tie 1 and 6
    }

    /** Every reading within [0, 1] gives a state below the count, and every state occurs. */
    @Test
    void statesCoverTheRangeExactly() {
        double[] levels = {0.0, 0.2, 0.4, 0.6, 0.8, 0.95, 1.0};
        for (StateMode m : new StateMode[] {StateMode.SONAR_SECTORS, StateMode.SONAR_NEAREST}) {
            StateEncoder e = m.create(PIONEER);
            Set<Integer> seen = new HashSet<>();
            java.util.SplittableRandom rnd = new java.util.SplittableRandom(3);
            for (int k = 0; k < 20_000; k++) {
                double[] s = new double[8];
                for (int i = 0; i < 8; i++) {
                    s[i] = rnd.nextInt(3) == 0 ? 1.0 : levels[rnd.nextInt(levels.length)];
                }
                int state = e.encode(new R(s));
                assertTrue(state >= 0 && state < e.stateCount(), m + " gave " + state);
                seen.add(state);
            }
            assertEquals(e.stateCount(), seen.size(), m + " reaches every state");
        }
    }

    @Test
    void readsTheSonarAloneAndIsLabelledBeyondTheThesis() {
        for (StateMode m : new StateMode[] {StateMode.SONAR_SECTORS, StateMode.SONAR_NEAREST}) {
            assertTrue(m.beyondThesis());
            assertFalse(m.needsAttention());
            assertEquals(EnumSet.of(StateEncoder.Input.SONAR), m.create(PIONEER).inputs());
        }
    }

    @Test
    void badReadingsAreNamed() {
        StateEncoder e = StateMode.SONAR_SECTORS.create(PIONEER);
        assertEquals("sonar has 3 values, expected 8",
                assertThrows(IllegalArgumentException.class, () -> e.encode(new R(new double[3]))).getMessage());
        double[] nan = SONAR.clone();
        nan[4] = Double.NaN;
        assertEquals("sonar[4] is NaN, not a finite number",
                assertThrows(IllegalArgumentException.class, () -> e.encode(new R(nan))).getMessage());
        assertEquals("the SECTORS sonar encoder needs the sonar values, got none",
                assertThrows(IllegalArgumentException.class, () -> e.encode(new R(null))).getMessage());
    }
}
