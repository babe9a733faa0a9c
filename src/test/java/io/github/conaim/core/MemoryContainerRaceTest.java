package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryContainer.Policy;
import java.util.Queue;
import java.util.SplittableRandom;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Members changed behind the container's back: writers go through the container and through the
 * members' own setters (which do not take the container's lock), while readers choose under
 * every policy. Evaluations come from a small set so that ties, all-zero weights and changes of
 * the maximum happen all the time. A choice must never fail and never be null.
 */
class MemoryContainerRaceTest {

    private static final int MEMBERS = 8;
    private static final double[] EVALS = {0.0, 0.5, 0.5, 1.0};
    private static final long RUN_NS = TimeUnit.MILLISECONDS.toNanos(1500);

    @Test
    @Timeout(value = 20, unit = TimeUnit.SECONDS)
    void eightThreadsOfMemberAndContainerWritesNeverBreakAChoice() throws Exception {
        Policy[] policies = Policy.values();
        MemoryContainer[] containers = new MemoryContainer[policies.length];
        for (int p = 0; p < policies.length; p++) {
            containers[p] = new MemoryContainer("RACE-" + policies[p], new SimulatedClock());
            containers[p].setPolicy(policies[p]);
            containers[p].setSeed(p);
            for (int i = 0; i < MEMBERS; i++) {
                containers[p].setI(i, 0.5, "m" + i);
            }
        }
        Queue<Throwable> errors = new ConcurrentLinkedQueue<>();
        AtomicLong reads = new AtomicLong();
        AtomicLong writes = new AtomicLong();
        CountDownLatch go = new CountDownLatch(1);
        Thread[] threads = new Thread[8];
        for (int t = 0; t < threads.length; t++) {
            final int role = t % 4; // 0: member setters, 1: container writes, 2 and 3: readers
            final int seed = t;
            threads[t] = new Thread(() -> {
                SplittableRandom rng = new SplittableRandom(seed);
                try {
                    go.await();
                    long end = System.nanoTime() + RUN_NS;
                    while (System.nanoTime() < end) {
                        MemoryContainer mc = containers[rng.nextInt(containers.length)];
                        int i = rng.nextInt(MEMBERS);
                        double e = EVALS[rng.nextInt(EVALS.length)];
                        switch (role) {
                            case 0: {
                                Memory m = mc.get(i);
                                m.setEvaluation(e);
                                m.setI(i);
                                writes.incrementAndGet();
                                break;
                            }
                            case 1:
                                if (rng.nextBoolean()) {
                                    mc.setI(i, e, i);
                                } else {
                                    mc.setEvaluation(e, i);
                                }
                                writes.incrementAndGet();
                                break;
                            default: {
                                Object info = mc.getI();
                                if (info == null) {
                                    throw new AssertionError(mc.getName() + " chose null among " + mc.size());
                                }
                                reads.incrementAndGet();
                            }
                        }
                    }
                } catch (Throwable e) {
                    errors.add(e);
                }
            }, "race-" + t);
            threads[t].start();
        }
        go.countDown();
        for (Thread t : threads) {
            t.join(TimeUnit.SECONDS.toMillis(10));
        }
        for (Throwable e : errors) {
            e.printStackTrace();
        }
        assertTrue(errors.isEmpty(), errors.size() + " failures, first: " + errors.peek());
        assertTrue(reads.get() > 1000 && writes.get() > 1000, "reads " + reads + ", writes " + writes);
        for (MemoryContainer mc : containers) {
            assertEquals(MEMBERS, mc.size());
        }
    }
}
