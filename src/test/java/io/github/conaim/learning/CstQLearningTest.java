package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Every rule of the CST learner, worked by hand. Actions are those of
 * {@link ActionSet#NON_ATTENTIVE}: 0 forward, 1 left, 2 right, 3 nothing; α = 0.5, γ = 0.9.
 */
class CstQLearningTest {

    private static final List<String> NAMES = List.of("MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT", "DO_NOTHING");
    private static final double EPS = 1e-12;

    @TempDir
    Path dir;

    private static CstQLearning scripted(CstOptions o, ScriptedRandom r) {
        return new CstQLearning(3, 4, r, o, NAMES);
    }

    private static CstOptions order(CstOptions.TieOrder t) {
        return CstOptions.DEFAULTS.withTieOrder(t);
    }

    // ---------------------------------------------------------------- options and factory

    @Test
    void defaultsAreDocumentedValues() {
        CstOptions d = CstOptions.DEFAULTS;
        assertEquals(CstOptions.EMeaning.GREEDY_IS_ONE_MINUS_EPSILON, d.eMeaning());
        assertEquals(CstOptions.RewardAlignment.ALIGNED, d.rewardAlignment());
        assertFalse(d.prefill());
        assertEquals(CstOptions.TieOrder.NAME_HASH, d.tieOrder());
        assertEquals(0.95, d.stickiness());
    }

    @Test
    void optionsAreValidated() {
        assertThrows(IllegalArgumentException.class, () -> CstOptions.DEFAULTS.withStickiness(1.5));
        assertThrows(IllegalArgumentException.class, () -> CstOptions.DEFAULTS.withStickiness(Double.NaN));
        assertThrows(NullPointerException.class, () -> CstOptions.DEFAULTS.withTieOrder(null));
        assertThrows(NullPointerException.class, () -> new CstOptions(null, CstOptions.RewardAlignment.ALIGNED,
                false, CstOptions.TieOrder.ACTION_ORDER, 0.95));
    }

    @Test
    void factoryBuildsEitherSemantics() {
        TabularLearner std = TabularLearner.create(LearnerSemantics.STANDARD, null, 5, ActionSet.NON_ATTENTIVE, 1L);
        assertInstanceOf(QLearning.class, std);
        assertEquals(LearnerSemantics.STANDARD, std.semantics());
        TabularLearner cst = TabularLearner.create(LearnerSemantics.CST, CstOptions.DEFAULTS.withPrefill(true), 5,
                ActionSet.NON_ATTENTIVE, 1L);
        CstQLearning c = assertInstanceOf(CstQLearning.class, cst);
        assertEquals(NAMES, c.actionNames());
        assertTrue(c.options().prefill());
        assertEquals(5, c.getStatesCount());
        assertEquals(4, c.getActionsCount());
        assertInstanceOf(CstQLearning.class, TabularLearner.create(LearnerSemantics.CST, null, 5, 4, 1L, NAMES));
        assertThrows(IllegalArgumentException.class,
                () -> TabularLearner.create(LearnerSemantics.CST, null, 5, 3, 1L, NAMES));
        assertThrows(NullPointerException.class, () -> TabularLearner.create(LearnerSemantics.CST, null, 5, 4, 1L, null));
        assertThrows(IllegalArgumentException.class, () -> new CstQLearning(5, 2, 1L, CstOptions.DEFAULTS,
                List.of("A", "A")));
        assertThrows(IllegalArgumentException.class, () -> new CstQLearning(5, 65, 1L, CstOptions.DEFAULTS,
                java.util.stream.IntStream.range(0, 65).mapToObj(i -> "a" + i).toList()));
    }

    // ---------------------------------------------------------------- sticky exploration

    /** e = 0 (GREEDY_IS_EPSILON, ε = 0): every draw u > 0 takes the random branch. */
    @Test
    void randomChoicesRepeatThePreviousActionUnlessVReachesB() {
        ScriptedRandom r = new ScriptedRandom();
        CstQLearning q = scripted(CstOptions.DEFAULTS.withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
        q.setE(0.0);
        assertEquals(0.0, q.getE());
        // no previous action: v is still drawn, then a uniform int
        r.add(0.5, 0.10, 2);
        assertEquals(2, q.getAction(0));
        q.update(0, 2, 0.0);
        // v < b: the previous action again, no int drawn
        r.add(0.5, 0.30);
        assertEquals(2, q.getAction(1));
        r.add(0.5, 0.9499);
        assertEquals(2, q.getAction(2));
        // v ≥ b (v = b exactly included): a fresh uniform draw
        r.add(0.5, 0.95, 1);
        assertEquals(1, q.getAction(0));
        q.update(0, 1, 0.0);
        r.add(0.5, 0.99, 3);
        assertEquals(3, q.getAction(0));
        // the previous action is the one given to update, not the last one returned
        r.add(0.5, 0.2);
        assertEquals(1, q.getAction(0));
        assertEquals(0, r.remaining());
    }

    @Test
    void seededExplorationComesInRunsOfAboutTwenty() {
        CstQLearning q = new CstQLearning(1, 4, 42L, CstOptions.DEFAULTS, NAMES);
        q.setEpsilon(1.0); // e = 0: always the random branch
        int repeats = 0;
        int previous = -1;
        int n = 20_000;
        for (int t = 0; t < n; t++) {
            int a = q.getAction(0);
            if (a == previous) {
                repeats++;
            }
            q.update(0, a, 0.0);
            previous = a;
        }
        // P(repeat) = b + (1 − b)/4 = 0.9625
        assertEquals(0.9625, repeats / (double) n, 0.006);
        // and the same seed gives the same sequence
        CstQLearning a = new CstQLearning(1, 4, 7L, CstOptions.DEFAULTS, NAMES);
        CstQLearning b = new CstQLearning(1, 4, 7L, CstOptions.DEFAULTS, NAMES);
        for (int t = 0; t < 200; t++) {
            int x = a.getAction(0);
            assertEquals(x, b.getAction(0));
            a.update(0, x, 1.0);
            b.update(0, x, 1.0);
        }
    }

    // ---------------------------------------------------------------- e

    /** State 0 has all actions recorded, left best: the greedy branch is left, no further draws. */
    @Test
    void eIsOneMinusEpsilonByDefault() {
        ScriptedRandom r = new ScriptedRandom();
        CstQLearning q = scripted(CstOptions.DEFAULTS, r);
        for (int a = 0; a < 4; a++) {
            q.setQ(a == 1 ? 1.0 : 0.0, 0, a);
        }
        q.setEpsilon(0.25);
        assertEquals(0.25, q.getEpsilon());
        assertEquals(0.75, q.getE());
        r.add(0.75); // u ≤ e (equality included): greedy
        assertEquals(1, q.getAction(0));
        r.add(0.7500001, 0.99, 3); // u > e: random
        assertEquals(3, q.getAction(0));
        assertEquals(0, r.remaining());
    }

    /** The training schedule's value is passed straight to e under GREEDY_IS_EPSILON. */
    @Test
    void trainingValueIsEWhenPassedStraight() {
        ScriptedRandom r = new ScriptedRandom();
        CstQLearning q = scripted(CstOptions.DEFAULTS.withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
        for (int a = 0; a < 4; a++) {
            q.setQ(a == 1 ? 1.0 : 0.0, 0, a);
        }
        q.setTrainingEpsilon(0.25);
        assertEquals(0.25, q.getE());
        assertEquals(0.75, q.getEpsilon()); // the probability of a random action
        r.add(0.25);
        assertEquals(1, q.getAction(0));
        r.add(0.5, 0.99, 0);
        assertEquals(0, q.getAction(0));
        q.setE(0.6);
        assertEquals(0.4, q.getEpsilon(), 1e-15);
        assertEquals(0, r.remaining());
    }

    /**
     * A test's ε is the probability of a random action under every e meaning: ε = 0.05 is e = 0.95,
     * so a draw of 0.9 is greedy and 0.96 random, with GREEDY_IS_EPSILON as with the default.
     */
    @Test
    void testEpsilonMeansTheSameUnderEveryEMeaning() {
        for (CstOptions.EMeaning m : CstOptions.EMeaning.values()) {
            ScriptedRandom r = new ScriptedRandom();
            CstQLearning q = scripted(CstOptions.DEFAULTS.withEMeaning(m), r);
            for (int a = 0; a < 4; a++) {
                q.setQ(a == 1 ? 1.0 : 0.0, 0, a);
            }
            q.setEpsilon(0.05);
            assertEquals(0.95, q.getE(), 1e-15, m.name());
            r.add(0.9);
            assertEquals(1, q.getAction(0), m.name());
            r.add(0.96, 0.99, 2);
            assertEquals(2, q.getAction(0), m.name());
            assertEquals(0, r.remaining());
        }
    }

    /** The default meaning maps a training value as a test's ε: e = 1 − v. */
    @Test
    void trainingValueIsEpsilonByDefault() {
        CstQLearning q = scripted(CstOptions.DEFAULTS, new ScriptedRandom());
        q.setTrainingEpsilon(0.3);
        assertEquals(0.7, q.getE(), 1e-15);
        assertEquals(0.3, q.getEpsilon(), 1e-15);
    }

    // ---------------------------------------------------------------- greedy branch

    @Test
    void nameHashOrderIsTheOrderAJavaHashMapIterates() {
        for (ActionSet set : List.of(ActionSet.NON_ATTENTIVE, ActionSet.GO_TO_SALIENCE)) {
            List<String> names = set.asList().stream().map(Action::name).toList();
            Map<String, Double> map = new HashMap<>();
            for (String n : names) {
                map.put(n, 0.0);
            }
            List<Integer> expected = new ArrayList<>();
            for (String n : map.keySet()) {
                expected.add(names.indexOf(n));
            }
            assertArrayEquals(expected.stream().mapToInt(Integer::intValue).toArray(), CstQLearning.hashMapOrder(names));
        }
        // NON_ATTENTIVE: right (bucket 0), left (6), forward (9), nothing (15)
        assertArrayEquals(new int[] {2, 1, 0, 3}, CstQLearning.hashMapOrder(NAMES));
        // one bucket (forward and rotate-away, both 9): list order
        assertArrayEquals(new int[] {0, 1, 2}, CstQLearning.hashMapOrder(
                List.of("MOVE_FORWARD", "ROTATE_AWAY_FROM_WINNER", "DO_NOTHING")));
        assertArrayEquals(new int[] {0, 1, 2}, CstQLearning.hashMapOrder(
                List.of("ROTATE_AWAY_FROM_WINNER", "MOVE_FORWARD", "DO_NOTHING")));
    }

    /** Q(0,·) = (1, 0.5, 1, 1): the first strict maximum in walking order wins, no draw for the tie. */
    @Test
    void tiesGoToTheFirstMaximumInTheTieOrder() {
        for (CstOptions.TieOrder t : CstOptions.TieOrder.values()) {
            ScriptedRandom r = new ScriptedRandom();
            CstQLearning q = scripted(order(t).withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
            q.setE(1.0);
            q.setQ(1.0, 0, 0);
            q.setQ(0.5, 0, 1);
            q.setQ(1.0, 0, 2);
            q.setQ(1.0, 0, 3);
            r.add(0.3);
            int expected = t == CstOptions.TieOrder.ACTION_ORDER ? 0 : 2; // forward, or right (walked first)
            assertEquals(expected, q.getAction(0), t.name());
            assertEquals(0, r.remaining());
        }
    }

    @Test
    void unknownStateIsARandomChoiceEvenInTheGreedyBranch() {
        ScriptedRandom r = new ScriptedRandom();
        CstQLearning q = scripted(CstOptions.DEFAULTS.withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
        q.setE(1.0);
        assertFalse(q.isKnown(1));
        r.add(0.0, 0.99, 3);
        assertEquals(3, q.getAction(1));
        q.update(1, 3, 0.0);
        r.add(0.5, 0.2); // sticky
        assertEquals(3, q.getAction(2));
        assertEquals(0, r.remaining());
    }

    /** Q(0, forward) = −1, Q(0, right) = −0.5 recorded; left and nothing unrecorded. */
    @Test
    void negativeBestWithUnrecordedActionsChoosesAmongTheUnrecorded() {
        ScriptedRandom r = new ScriptedRandom();
        CstQLearning q = scripted(CstOptions.DEFAULTS.withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
        q.setE(1.0);
        q.setQ(-1.0, 0, 0);
        q.setQ(-0.5, 0, 2);
        assertEquals(0b0101L, q.recordedMask(0));
        r.add(0.1, 0.99, 1); // uniform over [left, nothing]: index 1 is nothing
        assertEquals(3, q.getAction(0));
        r.add(0.1, 0.99, 0);
        assertEquals(1, q.getAction(0));
        // sticky: the previous action is returned although it is recorded (not in the list)
        q.update(1, 2, 0.0);
        r.add(0.1, 0.5);
        assertEquals(2, q.getAction(0));
        // once every action is recorded the negative best is taken: right, −0.5 > −1 > −2
        q.setQ(-2.0, 0, 1);
        q.setQ(-2.0, 0, 3);
        r.add(0.1);
        assertEquals(2, q.getAction(0));
        assertEquals(0, r.remaining());
    }

    /** A best of exactly 0 is not negative: the unrecorded actions are not tried. */
    @Test
    void zeroBestIsKeptOverUnrecordedActions() {
        ScriptedRandom r = new ScriptedRandom(0.1);
        CstQLearning q = scripted(CstOptions.DEFAULTS.withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
        q.setE(1.0);
        q.setQ(0.0, 0, 3);
        assertEquals(3, q.getAction(0));
        assertEquals(0, r.remaining());
    }

    // ---------------------------------------------------------------- bootstrap and late update

    @Test
    void bootstrapIsFlooredAtZero() {
        CstQLearning q = new CstQLearning(3, 4, 1L, CstOptions.DEFAULTS, NAMES);
        assertEquals(0.0, q.maxQsl(1)); // unknown
        for (int a = 0; a < 4; a++) {
            q.setQ(-2.0 - a, 1, a);
        }
        assertEquals(0.0, q.maxQsl(1)); // all negative
        q.setQ(0.7, 2, 3);
        assertEquals(0.7, q.maxQsl(2));
        q.update(0, 0, 0.0);
        q.update(1, 0, 1.0); // Q(0,F) = 0 + 0.5 (1 + 0.9·0 − 0)
        assertEquals(0.5, q.getQ(0, 0), EPS);
        q.update(2, 1, 1.0); // Q(1,F) = −2 + 0.5 (1 + 0.9·0.7 + 2) = −0.185
        assertEquals(-0.185, q.getQ(1, 0), EPS);
    }

    @Test
    void updateIsOneCallLate() {
        CstQLearning q = new CstQLearning(2, 4, 1L, CstOptions.DEFAULTS, NAMES);
        q.update(0, 1, 5.0); // nothing pending: the reward is used for nothing
        assertEquals(0, q.recordedMask(0));
        assertEquals(0, q.getPendingState());
        assertEquals(1, q.getPendingAction());
        assertEquals(1, q.getStickyAction());
        q.update(1, 2, 1.0); // Q(0,1) = 0.5 (1 + 0.9·0) = 0.5
        assertEquals(0.5, q.getQ(0, 1), EPS);
        assertEquals(0b0010L, q.recordedMask(0));
        assertFalse(q.isKnown(1));
        q.update(0, 3, 0.5); // Q(1,2) = 0.5 (0.5 + 0.9·0.5) = 0.475
        assertEquals(0.475, q.getQ(1, 2), EPS);
        q.update(1, 0, 2.0); // Q(0,3) = 0.5 (2 + 0.9·0.475) = 1.21375
        assertEquals(1.21375, q.getQ(0, 3), EPS);
        q.update(0, 1, 0.0); // Q(1,0) = 0.5 (0 + 0.9·1.21375) = 0.5461875
        assertEquals(0.5461875, q.getQ(1, 0), EPS);
        // the episode's end: Q(0,1) = 0.5 + 0.5 (1 + 0.9·0.5461875 − 0.5) = 0.995784375
        assertTrue(q.updatePending(1, 1.0));
        assertEquals(0.995784375, q.getQ(0, 1), EPS);
        assertEquals(-1, q.getPendingState());
        assertEquals(-1, q.getPendingAction());
        assertEquals(1, q.getStickyAction()); // kept
        assertFalse(q.updatePending(1, 1.0));
        // after clearPending the next update changes nothing
        double[] before = q.getActionValues(0);
        q.update(1, 2, 9.0);
        assertArrayEquals(before, q.getActionValues(0));
        assertEquals(0.475, q.getQ(1, 2), EPS);
        assertThrows(IllegalArgumentException.class, () -> q.update(0, 0, Double.NaN));
        assertThrows(IndexOutOfBoundsException.class, () -> q.update(2, 0, 0.0));
    }

    @Test
    void rememberTracksThePairWithoutLearning() {
        CstQLearning q = new CstQLearning(2, 4, 1L, CstOptions.DEFAULTS, NAMES);
        q.remember(0, 2);
        q.remember(1, 3);
        assertEquals(0, q.recordedMask(0));
        assertEquals(1, q.getPendingState());
        assertEquals(3, q.getStickyAction());
    }

    // ---------------------------------------------------------------- initialisation

    @Test
    void prefillRecordsEveryPairAtZero() {
        ScriptedRandom r = new ScriptedRandom();
        CstQLearning pre = scripted(order(CstOptions.TieOrder.ACTION_ORDER).withPrefill(true)
                .withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r);
        pre.setE(1.0);
        assertTrue(pre.isKnown(2));
        assertEquals(0b1111L, pre.recordedMask(2));
        r.add(0.5); // greedy over four recorded zeros: the first, forward
        assertEquals(0, pre.getAction(2));
        assertEquals(0, r.remaining());

        ScriptedRandom r2 = new ScriptedRandom();
        CstQLearning empty = scripted(order(CstOptions.TieOrder.ACTION_ORDER)
                .withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON), r2);
        empty.setE(1.0);
        assertFalse(empty.isKnown(2));
        r2.add(0.5, 0.99, 2); // unknown: a random choice
        assertEquals(2, empty.getAction(2));
        assertEquals(0, r2.remaining());

        pre.setQ(1.0, 1, 1);
        pre.clearQ();
        assertEquals(0b1111L, pre.recordedMask(1));
        assertEquals(0.0, pre.getQ(1, 1));
        empty.setQ(1.0, 1, 1);
        empty.clearQ();
        assertEquals(0L, empty.recordedMask(1));
    }

    // ---------------------------------------------------------------- checkpoints

    private static void run(CstQLearning q, int steps, long salt, List<Integer> out) {
        java.util.SplittableRandom world = new java.util.SplittableRandom(salt);
        for (int t = 0; t < steps; t++) {
            int s = world.nextInt(q.getStatesCount());
            int a = q.getAction(s);
            out.add(a);
            q.update(s, a, world.nextInt(3) - 1.0);
        }
    }

    @Test
    void checkpointGivesAnIdenticalContinuation() throws IOException {
        for (boolean prefill : new boolean[] {false, true}) {
            CstOptions o = CstOptions.DEFAULTS.withPrefill(prefill);
            CstQLearning a = new CstQLearning(50, 4, 11L, o, NAMES);
            a.setEpsilon(0.4);
            run(a, 400, 1L, new ArrayList<>());
            Path file = dir.resolve("q-" + prefill + ".bin");
            a.storeQ(file);
            long rng = a.getRandomState();
            assertTrue(a.getPendingState() >= 0);

            List<Integer> expected = new ArrayList<>();
            run(a, 400, 2L, expected);

            CstQLearning b = new CstQLearning(50, 4, 999L, o, NAMES);
            b.setEpsilon(0.4);
            b.recoverQ(file);
            b.setRandomState(rng);
            List<Integer> actual = new ArrayList<>();
            run(b, 400, 2L, actual);
            assertEquals(expected, actual);
            for (int s = 0; s < 50; s++) {
                assertArrayEquals(a.getActionValues(s), b.getActionValues(s));
                assertEquals(a.recordedMask(s), b.recordedMask(s));
            }
            assertEquals(a.getPendingState(), b.getPendingState());
            assertEquals(a.getPendingAction(), b.getPendingAction());
            assertEquals(a.getStickyAction(), b.getStickyAction());
        }
    }

    @Test
    void checkpointKeepsPendingAndStickySeparately() throws IOException {
        CstQLearning a = new CstQLearning(3, 4, 1L, CstOptions.DEFAULTS, NAMES);
        a.setQ(-0.0, 2, 3); // recorded −0.0 is kept bit for bit
        a.update(1, 2, 0.0);
        a.clearPending();
        Path file = dir.resolve("q.bin");
        a.storeQ(file);
        CstQLearning b = new CstQLearning(3, 4, 1L, CstOptions.DEFAULTS, NAMES);
        b.recoverQ(file);
        assertEquals(-1, b.getPendingState());
        assertEquals(2, b.getStickyAction());
        assertTrue(b.isRecorded(2, 3));
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(b.getQ(2, 3)));
        assertFalse(b.isKnown(0));
    }

    @Test
    void corruptOrMismatchedCheckpointsAreRefused() throws IOException {
        CstQLearning a = new CstQLearning(3, 4, 1L, CstOptions.DEFAULTS, NAMES);
        a.setQ(1.5, 1, 1);
        Path file = dir.resolve("q.bin");
        a.storeQ(file);
        byte[] bytes = Files.readAllBytes(file);

        byte[] flipped = bytes.clone();
        flipped[flipped.length - 1] ^= 1;
        Path bad = dir.resolve("bad.bin");
        Files.write(bad, flipped);
        CstQLearning b = new CstQLearning(3, 4, 1L, CstOptions.DEFAULTS, NAMES);
        QTableFileException e = assertThrows(QTableFileException.class, () -> b.recoverQ(bad));
        assertTrue(e.getMessage().contains("checksum"), e.getMessage());
        assertFalse(b.isKnown(1));

        Files.write(bad, java.util.Arrays.copyOf(bytes, bytes.length - 3));
        e = assertThrows(QTableFileException.class, () -> b.recoverQ(bad));
        assertTrue(e.getMessage().contains("truncated"), e.getMessage());

        CstQLearning other = new CstQLearning(4, 4, 1L, CstOptions.DEFAULTS, NAMES);
        e = assertThrows(QTableFileException.class, () -> other.recoverQ(file));
        assertTrue(e.getMessage().contains("3 states"), e.getMessage());

        // a STANDARD file is not a CST file, and the other way round
        Path std = dir.resolve("std.bin");
        new QLearning(3, 4, 1L).storeQ(std);
        e = assertThrows(QTableFileException.class, () -> b.recoverQ(std));
        assertTrue(e.getMessage().contains("magic"), e.getMessage());
        assertThrows(QTableFileException.class, () -> new QLearning(3, 4, 1L).recoverQ(file));
        assertThrows(QTableFileException.class, () -> b.recoverQ(dir.resolve("missing.bin")));
    }
}
