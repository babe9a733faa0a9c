package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The estimators of {@link StateInformation} on cases with known answers. */
class StateInformationTest {

    /** Pairs (positive, negative): (0.9, 0.8) 1, (0.9, 0.3) 1, (0.3, 0.8) 0, (0.3, 0.3) ½ → 2.5/4. */
    @Test
    void aucByHand() {
        assertEquals(0.625, StateInformation.auc(new double[] {0.9, 0.8, 0.3, 0.3},
                new boolean[] {true, false, true, false}), 1e-12);
        assertEquals(1.0, StateInformation.auc(new double[] {3, 2, 1}, new boolean[] {true, false, false}));
        assertEquals(0.0, StateInformation.auc(new double[] {1, 2, 3}, new boolean[] {true, false, false}));
        assertTrue(Double.isNaN(StateInformation.auc(new double[] {1, 2}, new boolean[] {true, true})));
    }

    /** The last k actions of a colliding episode are marked; none of a truncated one. */
    @Test
    void collisionWithinMarksTheLastK() {
        assertArrayEquals(new boolean[] {false, false, true, true, true}, StateInformation.collisionWithin(5, true, 3));
        assertArrayEquals(new boolean[] {true, true}, StateInformation.collisionWithin(2, true, 5));
        assertArrayEquals(new boolean[] {false, false, false}, StateInformation.collisionWithin(3, false, 2));
        assertThrows(IllegalArgumentException.class, () -> StateInformation.collisionWithin(3, true, 0));
    }

    /**
     * A state that decides the event: state 1 always, state 0 never. Training: 2 visits of each, so
     * p0 = ½, p(1) = (2 + ½)/3 = 5/6 and p(0) = ½/3 = 1/6. Held out: the same four steps, AUC 1;
     * CE(model) = −ln(5/6), CE(base) = ln 2, share = 1 − ln(6/5)/ln 2.
     */
    @Test
    void aDecidingStateByHand() {
        StateInformation.Result r = StateInformation.estimate(new int[] {0, 0, 1, 1},
                new boolean[] {false, false, true, true}, new int[] {0, 1, 1, 0}, new boolean[] {false, true, true, false});
        assertEquals(1.0, r.auc());
        assertEquals(1 - Math.log(6.0 / 5.0) / Math.log(2), r.entropyShare(), 1e-12);
        assertEquals(2, r.distinctStates());
        assertEquals(0.0, r.unseenShare());
        assertEquals(0.5, r.baseRate());
    }

    /** A held-out state never seen predicts the base rate and counts as unseen. */
    @Test
    void unseenStatesPredictTheBaseRate() {
        StateInformation.Result r = StateInformation.estimate(new int[] {0, 1, 1, 1},
                new boolean[] {true, false, false, false}, new int[] {7, 7, 0, 1}, new boolean[] {true, false, true, false});
        assertEquals(0.5, r.unseenShare());
        // scores: 7 → 0.25 (twice), 0 → (1 + .25)/2 = .625, 1 → .25/4 = .0625
        // positives {0.25, 0.625}, negatives {0.25, 0.0625}: (½ + 1 + 1 + 1)/4
        assertEquals(3.5 / 4, r.auc(), 1e-12);
    }

    /** States independent of the event: AUC near ½ and no entropy explained, on 20 000 steps. */
    @Test
    void anIndependentStateCarriesNothing() {
        SplittableRandom random = new SplittableRandom(3);
        int n = 20_000;
        int[] s = new int[n];
        boolean[] e = new boolean[n];
        int[] hs = new int[n];
        boolean[] he = new boolean[n];
        for (int i = 0; i < n; i++) {
            s[i] = random.nextInt(10);
            e[i] = random.nextDouble() < 0.2;
            hs[i] = random.nextInt(10);
            he[i] = random.nextDouble() < 0.2;
        }
        StateInformation.Result r = StateInformation.estimate(s, e, hs, he);
        assertEquals(0.5, r.auc(), 0.02);
        assertEquals(0.0, r.entropyShare(), 0.01);
        assertEquals(10, r.distinctStates());
    }

    /** A noisy but informative state: P(event | s) = s/9 gives an AUC well above ½ (≈ 0.76 analytically). */
    @Test
    void aGradedStateIsRankedByItsRate() {
        SplittableRandom random = new SplittableRandom(5);
        int n = 20_000;
        int[] s = new int[n];
        boolean[] e = new boolean[n];
        for (int i = 0; i < n; i++) {
            s[i] = random.nextInt(10);
            e[i] = random.nextDouble() < s[i] / 9.0;
        }
        StateInformation.Result r = StateInformation.estimate(s, e, s, e);
        // P(s_pos > s_neg) + ½ P(tie) for s uniform on 0..9 and P(pos | s) = s/9, computed exactly:
        double[] pos = new double[10];
        double[] neg = new double[10];
        for (int v = 0; v < 10; v++) {
            pos[v] = v / 9.0;
            neg[v] = 1 - v / 9.0;
        }
        double num = 0;
        double sp = 0;
        double sn = 0;
        for (int a = 0; a < 10; a++) {
            sp += pos[a];
            sn += neg[a];
            for (int b = 0; b < 10; b++) {
                num += pos[a] * neg[b] * (a > b ? 1 : a == b ? 0.5 : 0);
            }
        }
        assertEquals(num / (sp * sn), r.auc(), 0.01);
        assertTrue(r.entropyShare() > 0.1, "share " + r.entropyShare());
    }
}
