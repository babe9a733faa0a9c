package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class QLearningTest {

    private static QLearning learner(int states, int actions) {
        return new QLearning(states, actions, 1L);
    }

    @Test
    void startsAtZeroWithTheThesisParameters() {
        QLearning q = learner(10, 3);
        assertEquals(0.5, q.getAlpha());
        assertEquals(0.9, q.getGamma());
        assertEquals(0.95, q.getEpsilon());
        for (int s = 0; s < 10; s++) {
            for (int a = 0; a < 3; a++) {
                assertEquals(0.0, q.getQ(s, a));
            }
        }
        assertEquals(10, q.getStatesCount());
        assertEquals(3, q.getActionsCount());
    }

    /** α = 0.5, γ = 0.9, Q(s,a) = 2, r = 1, max Q(s') = 4: 2 + 0.5(1 + 3.6 − 2) = 3.3. */
    @Test
    void bootstrappedUpdateMatchesTheHandComputation() {
        QLearning q = learner(5, 3);
        q.setQ(2.0, 1, 2);
        q.setQ(4.0, 3, 0);
        q.setQ(-1.0, 3, 1);
        q.setQ(3.9, 3, 2);
        q.update(1, 2, 1.0, 3);
        assertEquals(3.3, q.getQ(1, 2), 1e-12);
        assertEquals(4.0, q.getQ(3, 0)); // only Q(s,a) changes
    }

    /** Terminal: 2 + 0.5(1 − 2) = 1.5, whatever the next state's values. */
    @Test
    void terminalUpdateIgnoresTheNextState() {
        QLearning q = learner(5, 3);
        q.setQ(2.0, 1, 2);
        q.setQ(4.0, 3, 0);
        q.updateTerminal(1, 2, 1.0);
        assertEquals(1.5, q.getQ(1, 2), 1e-12);
    }

    /** A self-loop: s' = s, so the max is read before the write: 0 + 0.5(1 + 0.9·0 − 0) = 0.5. */
    @Test
    void selfTransitionUsesTheOldValue() {
        QLearning q = learner(2, 2);
        q.update(0, 1, 1.0, 0);
        assertEquals(0.5, q.getQ(0, 1), 1e-15);
        q.update(0, 1, 1.0, 0); // 0.5 + 0.5(1 + 0.45 − 0.5) = 0.975
        assertEquals(0.975, q.getQ(0, 1), 1e-15);
    }

    @Test
    void otherAlphaAndGammaEnterTheRule() {
        QLearning q = learner(3, 2);
        q.setAlpha(0.1);
        q.setGamma(0.5);
        q.setQ(10.0, 2, 1);
        q.update(0, 0, -2.0, 2); // 0 + 0.1(−2 + 5 − 0) = 0.3
        assertEquals(0.3, q.getQ(0, 0), 1e-12);
    }

    @Test
    void maxQslAndBestActionReadTheRow() {
        QLearning q = learner(3, 4);
        q.setQ(-3.0, 1, 0);
        q.setQ(-1.0, 1, 1);
        q.setQ(-2.0, 1, 2);
        q.setQ(-5.0, 1, 3);
        assertEquals(-1.0, q.maxQsl(1));
        assertEquals(1, q.getBestAction(1));
        assertArrayEquals(new double[] {-3, -1, -2, -5}, q.getActionValues(1));
    }

    @Test
    void greedySelectionWithAUniqueBestNeverExplores() {
        QLearning q = learner(2, 4);
        q.setEpsilon(0.0);
        q.setQ(0.1, 0, 2);
        for (int i = 0; i < 1000; i++) {
            assertEquals(2, q.getAction(0));
        }
    }

    /** Ties: Q = [1, 3, 3, 0, 3] → actions 1, 2, 4 each with probability 1/3, the others never. */
    @Test
    void tiesAreBrokenUniformly() {
        QLearning q = learner(1, 5);
        q.setEpsilon(0.0);
        double[] row = {1, 3, 3, 0, 3};
        for (int a = 0; a < 5; a++) {
            q.setQ(row[a], 0, a);
        }
        int n = 30_000;
        int[] counts = new int[5];
        for (int i = 0; i < n; i++) {
            counts[q.getAction(0)]++;
        }
        assertEquals(0, counts[0]);
        assertEquals(0, counts[3]);
        double sigma = Math.sqrt(n * (1.0 / 3) * (2.0 / 3));
        for (int a : new int[] {1, 2, 4}) {
            assertEquals(n / 3.0, counts[a], 5 * sigma, "action " + a + " of counts " + java.util.Arrays.toString(counts));
        }
    }

    /** ε = 1: uniform over the 4 actions even with a clear best. */
    @Test
    void fullExplorationIsUniform() {
        QLearning q = learner(1, 4);
        q.setEpsilon(1.0);
        q.setQ(100.0, 0, 0);
        int n = 40_000;
        int[] counts = new int[4];
        for (int i = 0; i < n; i++) {
            counts[q.getAction(0)]++;
        }
        double sigma = Math.sqrt(n * 0.25 * 0.75);
        for (int c : counts) {
            assertEquals(n / 4.0, c, 5 * sigma);
        }
    }

    /** ε = 0.3, 4 actions, unique best: P(best) = 0.7 + 0.3/4 = 0.775; each other 0.075. */
    @Test
    void epsilonGreedyMixesGreedyAndUniform() {
        QLearning q = learner(1, 4);
        q.setEpsilon(0.3);
        q.setQ(5.0, 0, 1);
        int n = 40_000;
        int[] counts = new int[4];
        for (int i = 0; i < n; i++) {
            counts[q.getAction(0)]++;
        }
        assertEquals(0.775 * n, counts[1], 5 * Math.sqrt(n * 0.775 * 0.225));
        for (int a : new int[] {0, 2, 3}) {
            assertEquals(0.075 * n, counts[a], 5 * Math.sqrt(n * 0.075 * 0.925));
        }
    }

    @Test
    void sameSeedSameChoices() {
        QLearning a = new QLearning(4, 3, 77);
        QLearning b = new QLearning(4, 3, 77);
        a.setEpsilon(0.5);
        b.setEpsilon(0.5);
        for (int i = 0; i < 500; i++) {
            assertEquals(a.getAction(i % 4), b.getAction(i % 4));
        }
    }

    @Test
    void restoredRandomStateContinuesTheChoices() {
        QLearning a = new QLearning(4, 3, 11);
        a.setEpsilon(0.5);
        for (int i = 0; i < 37; i++) {
            a.getAction(i % 4);
        }
        long saved = a.getRandomState();
        int[] expected = new int[200];
        for (int i = 0; i < expected.length; i++) {
            expected[i] = a.getAction(i % 4);
        }
        QLearning b = new QLearning(4, 3, 12345);
        b.setEpsilon(0.5);
        b.setRandomState(saved);
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i], b.getAction(i % 4), "choice " + i);
        }
    }

    @Test
    void cstEIsTheGreedyProbability() {
        QLearning q = learner(1, 2);
        q.setE(0.9);
        assertEquals(0.1, q.getEpsilon(), 1e-15);
        q.setEpsilon(0.25);
        assertEquals(0.75, q.getE(), 1e-15);
    }

    @Test
    void clearQZeroesTheTable() {
        QLearning q = learner(3, 2);
        q.setQ(7.0, 2, 1);
        q.clearQ();
        assertEquals(0.0, q.getQ(2, 1));
    }

    @Test
    void badArgumentsAreRejectedWithTheirValue() {
        QLearning q = learner(3, 2);
        assertTrue(assertThrows(IndexOutOfBoundsException.class, () -> q.getQ(3, 0)).getMessage().contains("state 3"));
        assertTrue(assertThrows(IndexOutOfBoundsException.class, () -> q.getQ(0, -1)).getMessage().contains("action -1"));
        assertThrows(IndexOutOfBoundsException.class, () -> q.update(0, 0, 1.0, 5));
        assertThrows(IndexOutOfBoundsException.class, () -> q.getAction(-1));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> q.update(0, 0, Double.NaN, 1))
                .getMessage().contains("reward"));
        assertThrows(IllegalArgumentException.class, () -> q.updateTerminal(0, 0, Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> q.setQ(Double.NaN, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> q.setAlpha(1.5));
        assertThrows(IllegalArgumentException.class, () -> q.setGamma(-0.1));
        assertThrows(IllegalArgumentException.class, () -> q.setEpsilon(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new QLearning(0, 3, 1));
        assertThrows(IllegalArgumentException.class, () -> new QLearning(3, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new QLearning(Integer.MAX_VALUE, 2, 1));
    }
}
