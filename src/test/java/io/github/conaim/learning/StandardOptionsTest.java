package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The standard learner's options beyond the thesis: initial value, exploration bonus, double Q. */
class StandardOptionsTest {

    @TempDir
    Path dir;

    @Test
    void aFreshTableStartsAtTheInitialValueAndClearPutsItBack() {
        QLearning q = new QLearning(4, 3, 1L, StandardOptions.DEFAULTS.withInitialValue(2.5));
        for (int s = 0; s < 4; s++) {
            assertArrayEquals(new double[] {2.5, 2.5, 2.5}, q.getActionValues(s));
        }
        assertEquals(2.5, q.maxQsl(3));
        // α = 0.5, γ = 0.9: 2.5 + 0.5(1 + 0.9·2.5 − 2.5) = 2.875
        q.update(0, 1, 1.0, 2);
        assertEquals(2.875, q.getQ(0, 1), 1e-12);
        q.clearQ();
        assertEquals(2.5, q.getQ(0, 1));
        assertEquals(0.0, new QLearning(4, 3, 1L).getQ(2, 2), "the thesis's table starts at 0");
    }

    /**
     * β = 2, α = 0.5, γ = 0.9, next state at 0: first update n = 1, 0 + 0.5(1 + 2/1 − 0) = 1.5;
     * second n = 2, 1.5 + 0.5(1 + 2/√2 − 1.5) = 1.957107; in a test (inactive) neither bonus nor count.
     */
    @Test
    void theBonusIsBetaOverTheRootOfTheTrainingCount() {
        QLearning q = new QLearning(3, 2, 1L, StandardOptions.DEFAULTS.withExplorationBonus(2.0));
        q.update(0, 1, 1.0, 2);
        assertEquals(1.5, q.getQ(0, 1), 1e-12);
        assertEquals(1, q.getVisitCount(0, 1));
        q.update(0, 1, 1.0, 2);
        assertEquals(1.5 + 0.5 * (1 + 2 / Math.sqrt(2) - 1.5), q.getQ(0, 1), 1e-12);
        assertEquals(2, q.getVisitCount(0, 1));
        q.updateTerminal(1, 0, 0.0); // n = 1: 0 + 0.5(0 + 2 − 0) = 1
        assertEquals(1.0, q.getQ(1, 0), 1e-12);
        q.setExplorationBonusActive(false);
        q.update(2, 0, 1.0, 2); // 0 + 0.5(1 + 0) = 0.5, no bonus
        assertEquals(0.5, q.getQ(2, 0), 1e-12);
        assertEquals(0, q.getVisitCount(2, 0), "a test update is not counted");
    }

    /** The learner codelet turns the bonus on for a training schedule and off for a test one. */
    @Test
    void theCodeletGivesTheBonusInTrainingOnly() {
        QLearning q = new QLearning(2, 2, 1L, StandardOptions.DEFAULTS.withExplorationBonus(1.0));
        LearnerCodelet c = new LearnerCodelet(q, ActionSet.of(Action.MOVE_FORWARD, Action.DO_NOTHING),
                ActionRewards.thesis());
        c.setEpsilonSchedule(EpsilonSchedule.constant(0.0));
        q.update(0, 0, 0.0, 1);
        assertEquals(0.0, q.getQ(0, 0), 0.0, "test schedule: no bonus");
        c.setTrainingSchedule(EpsilonSchedule.constant(0.0));
        q.update(0, 0, 0.0, 1);
        assertEquals(0.5, q.getQ(0, 0), 1e-12, "training: 0.5 · (0 + 1/√1)");
    }

    /**
     * Double Q on 2 states × 2 actions, seed 9: the learner draws one double per update, A when it
     * is below 1/2. A's update bootstraps from B at A's argmax of s', B's from A at B's argmax.
     */
    @Test
    void doubleQUpdatesTheTableItsGeneratorDraws() {
        QLearning q = new QLearning(2, 2, 9L, StandardOptions.DEFAULTS.withDoubleQ(true));
        SplitMix64 twin = new SplitMix64(9L);
        double[] a = new double[4];
        double[] b = new double[4];
        // (0, 1) bootstraps from s' = 1, whose action 1 the terminal updates move in one table or the other
        double[][] rewards = {{1.0}, {2.0}, {0.5}, {-1.0}, {3.0}, {0.25}};
        for (double[] r : rewards) {
            boolean updateA = twin.nextDouble() < 0.5;
            double[] self = updateA ? a : b;
            double[] other = updateA ? b : a;
            int best = self[2] >= self[3] ? 0 : 1; // first maximum of s' = 1 in the updated table
            double target = r[0] + 0.9 * other[2 + best];
            self[1] += 0.5 * (target - self[1]);
            q.update(0, 1, r[0], 1);
            assertEquals((a[1] + b[1]) / 2, q.getQ(0, 1), 1e-12);
            // and a terminal update of (1, 1) with the same draw rule
            boolean termA = twin.nextDouble() < 0.5;
            double[] t = termA ? a : b;
            t[3] += 0.5 * (r[0] - t[3]);
            q.updateTerminal(1, 1, r[0]);
            assertEquals((a[3] + b[3]) / 2, q.getQ(1, 1), 1e-12);
        }
        assertTrue(a[1] != b[1], "both tables were drawn: A " + a[1] + ", B " + b[1]);
        assertEquals(twin.getState(), q.getRandomState(), "one draw per update");
    }

    @Test
    void doubleQActsOnTheMeanOfTheTables() {
        QLearning q = new QLearning(1, 3, 2L, StandardOptions.DEFAULTS.withDoubleQ(true));
        q.setEpsilon(0.0);
        q.setQ(1.0, 0, 2);
        assertEquals(2, q.getBestAction(0));
        assertEquals(1.0, q.maxQsl(0));
    }

    @Test
    void theTablesAndCountsSurviveAFileAndTheThesisFormatStays() throws Exception {
        StandardOptions all = new StandardOptions(0.75, 1.5, true);
        QLearning q = new QLearning(50, 3, 4L, all);
        q.update(3, 1, 1.0, 4);
        q.update(3, 1, 1.0, 4);
        q.updateTerminal(7, 2, -1.0);
        Path f = dir.resolve("q.bin");
        q.storeQ(f);
        QLearning back = new QLearning(50, 3, 4L, all);
        back.recoverQ(f);
        for (int s = 0; s < 50; s++) {
            assertArrayEquals(q.getActionValues(s), back.getActionValues(s), "state " + s);
            for (int a = 0; a < 3; a++) {
                assertEquals(q.getVisitCount(s, a), back.getVisitCount(s, a));
            }
        }
        assertEquals(2, back.getVisitCount(3, 1));
        // a single-table learner cannot read it, and a set learner cannot read a thesis file
        assertThrows(QTableFileException.class, () -> new QLearning(50, 3, 4L).recoverQ(f));
        Path plain = dir.resolve("plain.bin");
        new QLearning(50, 3, 4L, StandardOptions.DEFAULTS.withInitialValue(0.75)).storeQ(plain);
        assertEquals(50 * 3 * 0.75, sum(QTableFile.read(plain).values()), 1e-9, "qInit alone keeps the thesis's format");
        QTableFileException e = assertThrows(QTableFileException.class, () -> back.recoverQ(plain));
        assertTrue(e.getMessage().contains("single-table"), e.getMessage());
        // a flipped payload byte is caught by the checksum
        byte[] bytes = Files.readAllBytes(f);
        bytes[bytes.length - 3] ^= 1;
        Files.write(f, bytes);
        QTableFileException bad = assertThrows(QTableFileException.class, () -> back.recoverQ(f));
        assertTrue(bad.getMessage().contains("checksum"), bad.getMessage());
    }

    @Test
    void optionsAreRangeChecked() {
        assertThrows(IllegalArgumentException.class, () -> new StandardOptions(Double.NaN, 0, false));
        assertThrows(IllegalArgumentException.class, () -> new StandardOptions(0, -0.1, false));
        assertThrows(IllegalArgumentException.class, () -> new StandardOptions(0, Double.POSITIVE_INFINITY, false));
        assertTrue(StandardOptions.DEFAULTS.isDefault());
        assertFalse(StandardOptions.DEFAULTS.withDoubleQ(true).isDefault());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TabularLearner.create(
                LearnerSemantics.CST, CstOptions.DEFAULTS, StandardOptions.DEFAULTS.withInitialValue(1), 2, 2, 1L,
                List.of("A", "B")));
        assertTrue(e.getMessage().contains("CST"), e.getMessage());
    }

    private static double sum(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x;
        }
        return s;
    }
}
