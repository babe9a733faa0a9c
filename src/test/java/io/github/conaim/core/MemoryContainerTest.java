package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryContainer.Policy;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class MemoryContainerTest {

    private static final int DRAWS = 10_000;

    /** A container holding the infos 0..n-1 with the given evaluations. */
    private static MemoryContainer withEvaluations(Policy policy, long seed, double... evaluations) {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        mc.setPolicy(policy);
        mc.setSeed(seed);
        for (int i = 0; i < evaluations.length; i++) {
            mc.setI(i, evaluations[i]);
        }
        return mc;
    }

    private static int[] histogram(MemoryContainer mc, int draws) {
        int[] counts = new int[mc.size()];
        for (int k = 0; k < draws; k++) {
            counts[(Integer) mc.getI()]++;
        }
        return counts;
    }

    /**
     * As {@link #histogram}, with a write through the container before each draw: MAX/MIN ties
     * and the stable policies keep their choice until the next write (as CST), so each draw here
     * is a fresh one. The write leaves every evaluation and information as it was.
     */
    private static int[] histogramOfRedraws(MemoryContainer mc, int draws) {
        int[] counts = new int[mc.size()];
        for (int k = 0; k < draws; k++) {
            mc.setI(mc.getI(0), mc.getEvaluation(0), 0);
            counts[(Integer) mc.getI()]++;
        }
        return counts;
    }

    /** |count/n − p| within 5 binomial standard deviations. */
    private static void assertFrequency(double p, int count, int n, String what) {
        double sd = Math.sqrt(p * (1 - p) / n);
        double f = (double) count / n;
        assertTrue(Math.abs(f - p) <= 5 * sd, what + ": frequency " + f + " expected " + p + " ± " + 5 * sd);
    }

    // ---------------------------------------------------------------- policies

    @Test
    void defaultPolicyIsMax() {
        assertEquals(Policy.MAX, new MemoryContainer().getPolicy());
    }

    @Test
    void maxReturnsTheGreatestEvaluationAndMinTheSmallest() {
        MemoryContainer mc = withEvaluations(Policy.MAX, 1, 0.2, 0.9, -0.5, 0.4);
        assertEquals(1, mc.getI());
        assertEquals(0.9, mc.getEvaluation());
        mc.setPolicy(Policy.MIN);
        assertEquals(2, mc.getI());
        assertEquals(-0.5, mc.getEvaluation());
        assertEquals(2, mc.getLastI());
    }

    @Test
    void maxFollowsEvaluationChanges() {
        MemoryContainer mc = withEvaluations(Policy.MAX, 1, 0.2, 0.4, 0.8);
        assertEquals(2, mc.getI());
        mc.setEvaluation(0.1); // the last chosen, index 2
        assertEquals(1, mc.getI());
        mc.setEvaluation(0.95, 0);
        assertEquals(0, mc.getI());
    }

    @Test
    void maxTiesAreDrawnUniformly() {
        // three memories tie at 0.9; the 0.1 one is never chosen; each tied one 1/3 of the time
        MemoryContainer mc = withEvaluations(Policy.MAX, 7, 0.9, 0.1, 0.9, 0.9);
        int[] h = histogramOfRedraws(mc, 9000);
        assertEquals(0, h[1]);
        for (int i : new int[] {0, 2, 3}) {
            assertFrequency(1.0 / 3, h[i], 9000, "MAX tie member " + i);
        }
    }

    @Test
    void minTiesAreDrawnUniformly() {
        MemoryContainer mc = withEvaluations(Policy.MIN, 7, 0.5, 0.1, 0.1, 0.7);
        int[] h = histogramOfRedraws(mc, 8000);
        assertEquals(0, h[0]);
        assertEquals(0, h[3]);
        assertFrequency(0.5, h[1], 8000, "MIN tie member 1");
        assertFrequency(0.5, h[2], 8000, "MIN tie member 2");
    }

    @Test
    void maxAndMinHandleInfiniteAndNanEvaluations() {
        MemoryContainer all = withEvaluations(Policy.MAX, 3, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY);
        int[] h = histogramOfRedraws(all, 2000);
        assertTrue(h[0] > 0 && h[1] > 0, "all −∞ tie, both must be drawn");
        MemoryContainer nan = withEvaluations(Policy.MAX, 3, Double.NaN, 0.1, Double.NaN);
        assertEquals(1, nan.getI(), "a NaN evaluation never wins");
        nan.setPolicy(Policy.MIN);
        assertEquals(1, nan.getI());
        MemoryContainer pos = withEvaluations(Policy.MIN, 3, Double.POSITIVE_INFINITY);
        assertEquals(0, pos.getI());
    }

    @Test
    void nullEvaluationCountsAsZero() {
        MemoryContainer mc = withEvaluations(Policy.MAX, 1, -0.5, -0.1);
        MemoryObject nullEval = new MemoryObject("N", new SimulatedClock());
        nullEval.setI(99);
        nullEval.setEvaluation(null);
        mc.add(nullEval);
        assertEquals(99, mc.getI());
    }

    @Test
    void randomFlatDrawsEveryMemoryEquallyOftenRegardlessOfEvaluation() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_FLAT, 11, 0.0, 0.1, 5.0, 0.9);
        int[] h = histogram(mc, DRAWS);
        for (int i = 0; i < 4; i++) {
            assertFrequency(0.25, h[i], DRAWS, "RANDOM_FLAT member " + i);
        }
    }

    @Test
    void randomProportionalOneToThreeChoosesTheSecondThreeQuartersOfTheTime() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_PROPORTIONAL, 42, 1.0, 3.0);
        int[] h = histogram(mc, DRAWS);
        assertFrequency(0.75, h[1], DRAWS, "RANDOM_PROPORTIONAL 1:3");
        assertEquals(DRAWS, h[0] + h[1]);
    }

    @Test
    void randomProportionalFollowsTheEvaluations() {
        // 0.2 : 0.4 : 0.8 → 1/7, 2/7, 4/7
        MemoryContainer mc = withEvaluations(Policy.RANDOM_PROPORTIONAL, 5, 0.2, 0.4, 0.8);
        int[] h = histogram(mc, DRAWS);
        assertFrequency(1.0 / 7, h[0], DRAWS, "member 0");
        assertFrequency(2.0 / 7, h[1], DRAWS, "member 1");
        assertFrequency(4.0 / 7, h[2], DRAWS, "member 2");
    }

    @Test
    void randomProportionalNeverChoosesZeroOrNegativeEvaluationsWhileAnyIsPositive() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_PROPORTIONAL, 5, 0.0, -2.0, 0.5, 0.0);
        int[] h = histogram(mc, 2000);
        assertEquals(2000, h[2]);
    }

    @Test
    void randomProportionalWithNoPositiveEvaluationDrawsFlat() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_PROPORTIONAL, 5, 0.0, 0.0, -1.0);
        int[] h = histogram(mc, 9000);
        for (int i = 0; i < 3; i++) {
            assertFrequency(1.0 / 3, h[i], 9000, "flat fallback member " + i);
        }
    }

    @Test
    void randomFlatStableKeepsItsChoiceUntilAnEvaluationChanges() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_FLAT_STABLE, 3, 0.2, 0.4, 0.8);
        Object first = mc.getI();
        for (int k = 0; k < 1000; k++) {
            assertEquals(first, mc.getI());
        }
        // new information alone, in the chosen memory or another one, keeps the choice
        int other = ((Integer) first + 1) % 3;
        mc.setI(other, other); // same info, through setI(info, index): eval unchanged
        assertEquals(first, mc.getI(), "a write that leaves evaluations alone keeps the stable choice");
        // redraws happen on evaluation changes; over many of them the choice is uniform
        int[] h = new int[3];
        for (int k = 0; k < 6000; k++) {
            mc.setEvaluation(k % 2 == 0 ? 0.3 : 0.2, 0);
            int chosen = (Integer) mc.getI();
            for (int r = 0; r < 3; r++) {
                assertEquals(chosen, mc.getI(), "stable between changes");
            }
            h[chosen]++;
        }
        for (int i = 0; i < 3; i++) {
            assertFrequency(1.0 / 3, h[i], 6000, "RANDOM_FLAT_STABLE redraw member " + i);
        }
    }

    @Test
    void randomProportionalStableKeepsItsChoiceAndRedrawsProportionally() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_PROPORTIONAL_STABLE, 9, 1.0, 3.0);
        Object first = mc.getI();
        for (int k = 0; k < 1000; k++) {
            assertEquals(first, mc.getI());
        }
        // alternate (1, 3) and (2, 6): every step changes an evaluation, the ratio stays 1:3
        int second = 0;
        int n = 4000;
        for (int k = 0; k < n; k++) {
            double scale = k % 2 == 0 ? 2.0 : 1.0;
            mc.setEvaluation(1.0 * scale, 0);
            mc.setEvaluation(3.0 * scale, 1);
            int chosen = (Integer) mc.getI();
            assertEquals(chosen, mc.getI());
            second += chosen;
        }
        assertFrequency(0.75, second, n, "RANDOM_PROPORTIONAL_STABLE 1:3 redraws");
    }

    @Test
    void stablePoliciesRedrawWhenTheMembershipChanges() {
        MemoryContainer mc = withEvaluations(Policy.RANDOM_FLAT_STABLE, 21, 1.0);
        assertEquals(0, mc.getI());
        int[] h = new int[41];
        for (int k = 1; k <= 40; k++) {
            mc.setI(k, 1.0); // a new member each time: the stable choice must be redrawn
            h[(Integer) mc.getI()]++;
        }
        int distinct = 0;
        for (int c : h) {
            distinct += c > 0 ? 1 : 0;
        }
        // a choice kept across the 40 membership changes would give one distinct value
        assertTrue(distinct > 10, "redraws after membership changes gave only " + distinct + " distinct choices");
    }

    @Test
    void stableChoiceIsNotReplacedByTheMemoryLastWritten() {
        // regression: the stable choice used to be the container's "last" memory, which every write moves.
        // CST semantics: the choice is kept across reads and member-side changes, redrawn at each
        // write through the container; a redraw is a draw, not the memory just written.
        MemoryContainer mc = withEvaluations(Policy.RANDOM_PROPORTIONAL_STABLE, 4, 1.0, 1.0, 1.0, 1.0);
        int chosen = (Integer) mc.getI();
        for (int i = 0; i < 10; i++) {
            assertEquals(chosen, mc.getI(), "kept while nothing is written");
        }
        mc.get(chosen).setEvaluation(0.5); // a member's own setter is not a write through the container
        assertEquals(chosen, mc.getI());
        int[] h = new int[4];
        for (int k = 0; k < 400; k++) {
            mc.setI(3, 1.0, 3); // always the last memory written
            h[(Integer) mc.getI()]++;
        }
        for (int i = 0; i < 3; i++) {
            assertTrue(h[i] > 0, "a redraw may choose any member, not only the one written: " + java.util.Arrays.toString(h));
        }
        mc.setI(9, 1.0, "slot"); // a new named slot is a membership change
        assertNotNull(mc.getI());
    }

    @Test
    void iterateVisitsEveryMemoryInTurn() {
        MemoryContainer mc = withEvaluations(Policy.ITERATE, 0, 0.9, 0.1, 0.5);
        for (int k = 0; k < 9; k++) {
            assertEquals(k % 3, mc.getI());
            assertEquals(k % 3, mc.getLastI());
        }
        mc.setI(3, 0.0); // a fourth member joins the round
        List<Object> round = new ArrayList<>();
        for (int k = 0; k < 8; k++) {
            round.add(mc.getI());
        }
        assertEquals(List.of(0, 1, 2, 3, 0, 1, 2, 3), round);
    }

    @Test
    void everyPolicyReturnsNullOnAnEmptyContainer() {
        for (Policy p : Policy.values()) {
            MemoryContainer mc = new MemoryContainer("E");
            mc.setPolicy(p);
            assertNull(mc.getI(), p.name());
            assertNull(mc.getLastI(), p.name());
            assertNull(mc.getLast(), p.name());
            assertNull(mc.getEvaluation(), p.name());
            assertNull(mc.getTimestamp(), p.name());
        }
    }

    @Test
    void sameSeedGivesTheSameChoicesAndSetRandomIsUsed() {
        for (Policy p : new Policy[] {Policy.RANDOM_FLAT, Policy.RANDOM_PROPORTIONAL, Policy.MAX}) {
            MemoryContainer a = withEvaluations(p, 1234, 0.5, 0.5, 0.5, 0.25);
            MemoryContainer b = withEvaluations(p, 1234, 0.5, 0.5, 0.5, 0.25);
            List<Object> sa = new ArrayList<>();
            List<Object> sb = new ArrayList<>();
            for (int k = 0; k < 200; k++) {
                sa.add(a.getI());
                sb.add(b.getI());
            }
            assertEquals(sa, sb, p.name());
            MemoryContainer c = withEvaluations(p, 1234, 0.5, 0.5, 0.5, 0.25);
            c.setRandom(new SplittableRandom(99));
            List<Object> sc = new ArrayList<>();
            for (int k = 0; k < 200; k++) {
                sc.add(c.getI());
            }
            assertFalse(sa.equals(sc), p.name() + ": another generator must give another sequence");
        }
    }

    @Test
    void setPolicyRejectsNullAndRestartsStableChoice() {
        MemoryContainer mc = withEvaluations(Policy.MAX, 0, 0.1, 0.2);
        assertThrows(NullPointerException.class, () -> mc.setPolicy(null));
        mc.setPolicy(Policy.ITERATE);
        assertEquals(Policy.ITERATE, mc.getPolicy());
    }

    // ---------------------------------------------------------------- writes and reads

    @Test
    void setIAddsANewUnnamedMemoryWithEvaluationZero() {
        SimulatedClock clock = new SimulatedClock(300);
        MemoryContainer mc = new MemoryContainer("C", clock);
        assertEquals(0, mc.setI("a"));
        assertEquals(1, mc.setI("b"));
        assertEquals(2, mc.size());
        assertEquals(0.0, mc.getEvaluation(0));
        assertEquals("", mc.get(0).getName());
        assertEquals("b", mc.getLastI(), "the memory just written is the last one");
        assertEquals(300L, mc.getTimestamp(1));
        assertTrue(mc.get(0) instanceof MemoryObject);
    }

    @Test
    void setIWithEvaluationAddsAMemory() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        assertEquals(0, mc.setI("a", 0.3));
        assertEquals(1, mc.setI("b", 0.6));
        assertEquals(0.3, mc.getEvaluation(0));
        assertEquals(0.6, mc.getEvaluation(1));
        assertEquals(0.6, mc.getEvaluation(), "evaluation of the last written");
    }

    @Test
    void setIAtAnIndexChangesOnlyThatMemory() {
        SimulatedClock clock = new SimulatedClock();
        MemoryContainer mc = new MemoryContainer("C", clock);
        mc.setI("a", 0.3);
        mc.setI("b", 0.6);
        clock.advance(50);
        mc.setI("A", 0);
        assertEquals("A", mc.getI(0));
        assertEquals("b", mc.getI(1));
        assertEquals(0.3, mc.getEvaluation(0), "setI(info, index) keeps the evaluation");
        assertEquals(50L, mc.getTimestamp(0));
        assertEquals(0L, mc.getTimestamp(1));
        assertSame(mc.get(0), mc.getLast());
        mc.setI("B", 0.9, 1);
        assertEquals("B", mc.getI(1));
        assertEquals(0.9, mc.getEvaluation(1));
        assertSame(mc.get(1), mc.getLast());
        assertEquals(2, mc.size());
    }

    @Test
    void indexedWritesPastTheEndAreIgnoredAsCstButNegativeOnesThrow() {
        MemoryContainer mc = new MemoryContainer("WHEELS", new SimulatedClock());
        mc.setI("a", 0.25);
        assertFalse(mc.isStrict(), "lenient (CST) by default");
        mc.setI("x", 1);
        mc.setI("x", 0.5, 3);
        mc.setEvaluation(0.5, 1);
        assertEquals(1, mc.size());
        assertEquals("a", mc.getI(0), "an ignored write changes nothing");
        assertEquals(0.25, mc.getEvaluation(0));
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setI("x", -1), "CST's list throws for -1 too");
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setEvaluation(0.5, -1));
    }

    @Test
    void indexedWritesOutOfRangeThrowNamingTheContainer() {
        MemoryContainer mc = new MemoryContainer("WHEELS", new SimulatedClock());
        mc.setStrict(true);
        mc.setI("a");
        IndexOutOfBoundsException e = assertThrows(IndexOutOfBoundsException.class, () -> mc.setI("x", 1));
        assertTrue(e.getMessage().contains("WHEELS") && e.getMessage().contains("1"), e.getMessage());
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setI("x", -1));
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setI("x", 0.5, 3));
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setEvaluation(0.5, 1));
        assertThrows(IndexOutOfBoundsException.class, () -> mc.setEvaluation(0.5, -1));
        assertEquals(1, mc.size());
    }

    @Test
    void indexedReadsOutOfRangeAnswerNull() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        mc.setI("a");
        for (int bad : new int[] {-1, 1, 100}) {
            assertNull(mc.getI(bad));
            assertNull(mc.get(bad));
            assertNull(mc.getEvaluation(bad));
            assertNull(mc.getTimestamp(bad));
        }
    }

    @Test
    void setIWithTypeKeepsOneSlotPerTypeIgnoringCase() {
        SimulatedClock clock = new SimulatedClock();
        MemoryContainer mc = new MemoryContainer("WHEELS", clock);
        assertEquals(0, mc.setI("fwd", 1.0, "Forward"));
        assertEquals(1, mc.setI("stop", 0.0, "Stop"));
        clock.advance(100);
        assertEquals(0, mc.setI("fwd2", 0.0, "FORWARD"));
        assertEquals(2, mc.size());
        assertEquals("fwd2", mc.getI(0));
        assertEquals(0.0, mc.getEvaluation(0));
        assertEquals(100L, mc.getTimestamp(0));
        assertEquals("Forward", mc.get(0).getName(), "the slot keeps the name it was created with");
        assertSame(mc.get(0), mc.getLast());
    }

    @Test
    void namedAndFunctionalReads() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        mc.setI("a", 0.1, "A");
        mc.setI("b", 0.7, "B");
        mc.setI("c", 0.4, "C");
        assertEquals("b", mc.getI("B"));
        assertNull(mc.getI("b"), "getI(String) compares names exactly, as CST");
        assertNull(mc.getI("Z"));
        assertSame(mc.get(2), mc.getInternalMemory("C"));
        assertNull(mc.getInternalMemory("Z"));
        assertEquals("c", mc.getI((Memory m) -> m.getEvaluation() > 0.2 && m.getEvaluation() < 0.5));
        assertNull(mc.getI((Memory m) -> m.getEvaluation() > 5));
        assertEquals("a", mc.getI((Memory x, Memory y) -> x.getEvaluation() <= y.getEvaluation() ? x : y));
        assertNull(new MemoryContainer().getI((Memory x, Memory y) -> x));
    }

    @Test
    void setEvaluationActsOnTheLastChosenOrWrittenMemory() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        mc.setEvaluation(0.5); // nothing chosen yet: no effect, no error
        mc.setI("a", 0.1);
        mc.setI("b", 0.2);
        mc.setEvaluation(0.8); // "b" was written last
        assertEquals(0.8, mc.getEvaluation(1));
        assertEquals(0.1, mc.getEvaluation(0));
        mc.getI(); // MAX: b
        mc.setPolicy(Policy.MIN);
        mc.getI(); // MIN: a
        mc.setEvaluation(0.9);
        assertEquals(0.9, mc.getEvaluation(0));
        mc.setEvaluation(0.05, 1);
        assertEquals(0.05, mc.getEvaluation(1));
    }

    @Test
    void addReturnsTheIndexAndIgnoresNull() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        MemoryObject mo = new MemoryObject("M", new SimulatedClock());
        assertEquals(0, mc.add(mo));
        assertEquals(-1, mc.add(null));
        assertEquals(1, mc.add(new MemoryObject()));
        assertSame(mo, mc.get(0));
        assertEquals(2, mc.size());
    }

    @Test
    void getAllMemoriesIsASnapshotInIndexOrder() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        mc.setI("a");
        mc.setI("b");
        List<Memory> all = mc.getAllMemories();
        assertEquals(2, all.size());
        assertSame(mc.get(0), all.get(0));
        assertSame(mc.get(1), all.get(1));
        all.clear();
        assertEquals(2, mc.size());
    }

    @Test
    void getTimestampIsThatOfTheLastChosenMemory() {
        SimulatedClock clock = new SimulatedClock(10);
        MemoryContainer mc = new MemoryContainer("C", clock);
        mc.setI("old", 0.9);
        clock.set(20);
        mc.setI("new", 0.1);
        assertEquals(20L, mc.getTimestamp(), "last written");
        mc.getI(); // MAX chooses "old"
        assertEquals(10L, mc.getTimestamp());
    }

    @Test
    void nameTypeAndIdBelongToTheContainer() {
        MemoryContainer mc = new MemoryContainer("A");
        assertEquals("A", mc.getName());
        mc.setName("B");
        assertEquals("B", mc.getName());
        mc.setType("C");
        assertEquals("C", mc.getName());
        mc.setId(3L);
        assertEquals(3L, mc.getId());
        assertTrue(mc.toString().contains("C"));
    }

    @Test
    void observersSeeWritesToPresentAndFutureMemories() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock());
        mc.setI("a", 0.1, "A");
        AtomicInteger calls = new AtomicInteger();
        MemoryObserver obs = calls::incrementAndGet;
        mc.addMemoryObserver(obs);
        mc.setI("a2", 0.1, "A"); // existing memory
        assertEquals(1, calls.get());
        mc.setI("b", 0.2, "B"); // new memory, observed from its creation
        assertEquals(2, calls.get());
        mc.setI("b2", 1);
        mc.setI("c", 0.3);
        MemoryObject added = new MemoryObject("D", new SimulatedClock());
        mc.add(added);
        added.setI("d");
        assertEquals(5, calls.get());
        mc.setEvaluation(0.9, 0); // evaluations do not notify
        assertEquals(5, calls.get());
        mc.removeMemoryObserver(obs);
        mc.setI("a3", 0);
        mc.setI("e", 0.1);
        assertEquals(5, calls.get());
    }

    @Test
    void clockOfCreatedMemoriesFollowsSetClock() {
        MemoryContainer mc = new MemoryContainer("C", new SimulatedClock(5));
        mc.setI("a", 0.1, "A");
        SimulatedClock other = new SimulatedClock(700);
        mc.setClock(other);
        assertSame(other, mc.getClock());
        mc.setI("a2", 0.1, "A");
        mc.setI("b", 0.2, "B");
        assertEquals(700L, mc.getTimestamp(0), "held memory objects move to the new clock");
        assertEquals(700L, mc.getTimestamp(1));
    }

    @Test
    void nestedContainerIsChosenByItsOwnChoiceAndWrittenAtTheSameIndex() {
        // CST's double indirection: an inner container is one member of the outer one
        MemoryContainer outer = new MemoryContainer("OUTER", new SimulatedClock());
        MemoryContainer inner = new MemoryContainer("INNER", new SimulatedClock());
        inner.setI(0);
        outer.add(inner);
        assertEquals(0, outer.getI());
        outer.setI(1, 0.5, 0);
        assertEquals(1, outer.getI());
        assertEquals(1, inner.size(), "written in place, not appended");
        outer.setEvaluation(0.6, 0);
        assertEquals(0.6, outer.getEvaluation());
        assertEquals(0.6, inner.getEvaluation(0));
        outer.setI(2, 0);
        assertEquals(2, inner.getI(0));
    }
}
