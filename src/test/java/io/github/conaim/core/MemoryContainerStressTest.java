package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryContainer.Policy;
import java.util.HashSet;
import java.util.List;
import java.util.Queue;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Eight threads write their own slot of one container and read the shared choice for two
 * seconds, while the policy flips between MAX and RANDOM_PROPORTIONAL.
 */
class MemoryContainerStressTest {

    private static final int THREADS = 8;
    private static final Pattern PAIR = Pattern.compile("timestamp=(\\d+),.*I=(\\d+),");
    private static final long DURATION_NS = TimeUnit.SECONDS.toNanos(2);

    /** What a writer puts in its slot: who wrote it and its write counter. */
    record Sample(int slot, long seq) { }

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void eightThreadsWritingAndReadingKeepTheContainerConsistent() throws Exception {
        MemoryContainer mc = new MemoryContainer("STRESS", new SimulatedClock());
        mc.setSeed(17);
        AtomicLong notifications = new AtomicLong();
        mc.addMemoryObserver(notifications::incrementAndGet);
        Queue<Throwable> errors = new ConcurrentLinkedQueue<>();
        long[] writes = new long[THREADS];
        long[] reads = new long[THREADS];
        CountDownLatch go = new CountDownLatch(1);
        Thread[] threads = new Thread[THREADS];
        for (int k = 0; k < THREADS; k++) {
            final int slot = k;
            threads[k] = new Thread(() -> {
                SplittableRandom rng = new SplittableRandom(1000 + slot);
                long[] lastSeen = new long[THREADS];
                java.util.Arrays.fill(lastSeen, -1);
                long seq = 0;
                try {
                    go.await();
                    long deadline = System.nanoTime() + DURATION_NS;
                    while (System.nanoTime() < deadline) {
                        int index = mc.setI(new Sample(slot, seq), rng.nextDouble(), "slot-" + slot);
                        if (!("slot-" + slot).equals(mc.get(index).getName())) {
                            throw new AssertionError("setI returned index " + index + " of another slot");
                        }
                        seq++;
                        Sample s = (Sample) mc.getI();
                        check(s, lastSeen);
                        Sample own = (Sample) mc.getI("slot-" + slot);
                        if (own.seq() != seq - 1) {
                            throw new AssertionError("slot " + slot + " lost a write: " + own.seq() + " != " + (seq - 1));
                        }
                        Sample other = (Sample) mc.getI("slot-" + rng.nextInt(THREADS));
                        if (other != null) {
                            check(other, lastSeen);
                        }
                        Memory last = mc.getLast();
                        if (last == null || !mc.getAllMemories().contains(last)) {
                            throw new AssertionError("getLast is not in the container");
                        }
                        if (mc.size() > THREADS) {
                            throw new AssertionError("more memories than slots: " + mc.size());
                        }
                        if (slot == 0 && seq % 64 == 0) {
                            mc.setPolicy(mc.getPolicy() == Policy.MAX ? Policy.RANDOM_PROPORTIONAL : Policy.MAX);
                        }
                        reads[slot] += 3;
                    }
                } catch (Throwable e) {
                    errors.add(e);
                }
                writes[slot] = seq;
            }, "stress-" + k);
            threads[k].start();
        }
        go.countDown();
        for (Thread t : threads) {
            t.join(TimeUnit.SECONDS.toMillis(30));
            assertFalse(t.isAlive(), t.getName() + " did not finish");
        }
        assertTrue(errors.isEmpty(), () -> "errors: " + errors);

        // invariants at the end
        assertEquals(THREADS, mc.size(), "one memory per slot");
        Set<String> names = new HashSet<>();
        long totalWrites = 0;
        for (int k = 0; k < THREADS; k++) {
            assertTrue(writes[k] > 0, "thread " + k + " wrote nothing");
            Sample last = (Sample) mc.getI("slot-" + k);
            assertNotNull(last);
            assertEquals(new Sample(k, writes[k] - 1), last, "the last write of thread " + k + " is present");
            totalWrites += writes[k];
        }
        for (Memory m : mc.getAllMemories()) {
            names.add(m.getName());
        }
        assertEquals(THREADS, names.size(), "distinct slots: " + names);
        assertEquals(totalWrites, notifications.get(), "every write notified the observer exactly once");
        mc.getI();
        Memory chosen = mc.getLast();
        List<Memory> all = mc.getAllMemories();
        assertTrue(all.contains(chosen));
        mc.setPolicy(Policy.MAX);
        mc.getI();
        double max = all.stream().mapToDouble(Memory::getEvaluation).max().orElseThrow();
        assertEquals(max, mc.getEvaluation());
        assertSame(mc.getLast(), all.stream().filter(m -> m.getEvaluation() == max).findFirst().orElseThrow());
    }

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void aMemoryObjectNeverShowsTheInformationOfOneWriteWithTheTimeOfAnother() throws Exception {
        // each writer's clock reads its own slot number times a million: the pair tells who wrote it
        ThreadLocal<Integer> slotOfThread = ThreadLocal.withInitial(() -> -1);
        MemoryObject mo = new MemoryObject("SHARED", () -> slotOfThread.get() * 1_000_000L);
        Queue<Throwable> errors = new ConcurrentLinkedQueue<>();
        CountDownLatch go = new CountDownLatch(1);
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(500);
        Thread[] threads = new Thread[THREADS];
        for (int k = 0; k < THREADS; k++) {
            final int slot = k;
            threads[k] = new Thread(() -> {
                slotOfThread.set(slot);
                try {
                    go.await();
                    while (System.nanoTime() < deadline) {
                        mo.setI(slot);
                        // toString reads the memory once: its I and timestamp must come from one write
                        Matcher m = PAIR.matcher(mo.toString());
                        if (!m.find()) {
                            throw new AssertionError("unexpected toString: " + mo);
                        }
                        long t = Long.parseLong(m.group(1));
                        int writer = Integer.parseInt(m.group(2));
                        if (t != writer * 1_000_000L) {
                            throw new AssertionError("torn pair: I=" + writer + " with timestamp " + t);
                        }
                    }
                } catch (Throwable e) {
                    errors.add(e);
                }
            });
            threads[k].start();
        }
        go.countDown();
        for (Thread t : threads) {
            t.join(TimeUnit.SECONDS.toMillis(30));
        }
        assertTrue(errors.isEmpty(), () -> "errors: " + errors);
        MemoryObject copy = new MemoryObject("SHARED", () -> 0L);
        copy.setI(mo.getI());
        copy.setTimestamp(((Integer) mo.getI()) * 1_000_000L);
        assertEquals(copy.getTimestamp(), mo.getTimestamp(), "the final pair is one write's");
    }

    /** Per slot, the sequence numbers a reader sees never go backwards. */
    private static void check(Sample s, long[] lastSeen) {
        if (s == null) {
            throw new AssertionError("null choice from a non-empty container");
        }
        if (s.seq() < lastSeen[s.slot()]) {
            throw new AssertionError("slot " + s.slot() + " went back from " + lastSeen[s.slot()] + " to " + s.seq());
        }
        lastSeen[s.slot()] = s.seq();
    }
}
