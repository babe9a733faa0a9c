package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * CST's threaded mode. Synchronisation is by latches with generous timeouts, never by sleeping;
 * the only time measured is the one-second shutdown contract.
 */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class ThreadedModeTest {

    private static final long WAIT_S = 10;
    private static final AtomicInteger UNIQUE = new AtomicInteger();
    private Mind mind;

    @AfterEach
    void stopTheMind() {
        if (mind != null && mind.isRunning()) {
            mind.shutDown();
        }
    }

    private static String unique(String base) {
        return base + "-" + UNIQUE.incrementAndGet();
    }

    /** A codelet that counts its runs down a latch (and then keeps running). */
    private static Probe ticking(String name, long timeStep, CountDownLatch latch) {
        Probe p = new Probe(name, latch::countDown);
        p.setTimeStep(timeStep);
        return p;
    }

    private static List<Thread> liveThreadsNamed(String threadName) {
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.getName().equals(threadName) && t.isAlive())
                .toList();
    }

    private static void await(CountDownLatch latch, String what) throws InterruptedException {
        assertTrue(latch.await(WAIT_S, TimeUnit.SECONDS), "timed out waiting for " + what);
    }

    @Test
    void startRunsEveryCodeletRepeatedlyOnItsOwnThread() throws Exception {
        mind = new Mind();
        CountDownLatch a = new CountDownLatch(5);
        CountDownLatch b = new CountDownLatch(5);
        Probe pa = ticking(unique("a"), 5, a);
        Probe pb = ticking(unique("b"), 7, b);
        mind.insertCodelet(pa);
        mind.insertCodelet(pb);
        mind.start();
        assertTrue(mind.isRunning());
        await(a, "codelet a to run 5 times");
        await(b, "codelet b to run 5 times");
        assertTrue(pa.isRunning() && pb.isRunning());
        assertEquals(1, liveThreadsNamed("codelet-" + pa.getName()).size());
        assertEquals(1, liveThreadsNamed("codelet-" + pb.getName()).size());
        assertTrue(mind.shutDown());
        // as CST, the threaded loop accesses the memories before every run
        assertEquals(pa.procCount.get(), pa.accessCount.get());
        assertEquals(pa.procCount.get(), pa.activationCount.get());
    }

    @Test
    void shutDownStopsEveryCodeletWithinOneSecond() throws Exception {
        mind = new Mind();
        CountDownLatch fastRan = new CountDownLatch(1);
        CountDownLatch slowRan = new CountDownLatch(1);
        Probe fast = ticking(unique("fast"), 1, fastRan);
        Probe slow = ticking(unique("slow"), 60_000, slowRan); // sleeping a minute between runs
        Probe subscriber = new Probe(unique("subscriber")); // waiting for a change that never comes
        subscriber.addInput(mind.createMemoryObject("NEVER"));
        subscriber.setIsMemoryObserver(true);
        List<Probe> all = List.of(fast, slow, subscriber);
        all.forEach(mind::insertCodelet);
        mind.start();
        await(fastRan, "the fast codelet");
        await(slowRan, "the slow codelet's first run");
        long t0 = System.nanoTime();
        boolean stopped = mind.shutDown();
        long elapsedMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
        assertTrue(stopped, "shutDown must report that every thread ended");
        assertTrue(elapsedMs < 1000, "shutDown took " + elapsedMs + " ms");
        assertFalse(mind.isRunning());
        for (Probe p : all) {
            assertFalse(p.isRunning(), p.getName());
            assertTrue(liveThreadsNamed("codelet-" + p.getName()).isEmpty(), p.getName() + "'s thread is alive");
        }
        assertEquals(0, subscriber.procCount.get());
        int runs = fast.procCount.get();
        assertEquals(runs, fast.procCount.get(), "no run after the threads ended");
    }

    @Test
    void shutDownGivesUpAfterOneSecondOnACodeletStuckInProc() throws Exception {
        mind = new Mind();
        CountDownLatch entered = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        Probe stuck = new Probe(unique("stuck"), () -> {
            entered.countDown();
            boolean interrupted = false;
            while (release.getCount() > 0) {
                try {
                    release.await();
                } catch (InterruptedException e) {
                    interrupted = true; // a stubborn codelet ignores the interrupt
                }
            }
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        });
        mind.insertCodelet(stuck);
        mind.start();
        await(entered, "the stuck codelet");
        long t0 = System.nanoTime();
        boolean stopped = mind.shutDown();
        long elapsedMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
        assertFalse(stopped, "a thread that did not end must be reported");
        assertTrue(elapsedMs < 2000, "shutDown must give up after its one-second budget, took " + elapsedMs);
        release.countDown();
        assertTrue(stuck.join(WAIT_S * 1000), "released, the thread ends");
    }

    @Test
    void aThrowingCodeletIsLoggedCountedRetriedAndTheMindLivesOn() throws Exception {
        PrintStream originalErr = System.err;
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        System.setErr(new PrintStream(captured, true, StandardCharsets.UTF_8));
        try {
            mind = new Mind();
            String name = unique("Faulty");
            CountDownLatch attempts = new CountDownLatch(4);
            Probe faulty = new Probe(name, () -> {
                attempts.countDown();
                throw new IllegalStateException("sensor unplugged");
            });
            faulty.setTimeStep(2);
            AtomicReference<CountDownLatch> healthyRuns = new AtomicReference<>(new CountDownLatch(0));
            Probe healthy = new Probe(unique("healthy"), () -> healthyRuns.get().countDown());
            healthy.setTimeStep(2);
            mind.insertCodelet(faulty);
            mind.insertCodelet(healthy);
            mind.start();
            await(attempts, "4 attempts of the failing codelet");
            // the fourth attempt started after the third failure was counted and logged
            assertTrue(faulty.getFailureCount() >= 3, "failures counted: " + faulty.getFailureCount());
            assertTrue(mind.getFailureCount() >= 3);
            assertEquals("sensor unplugged", faulty.getLastFailure().getMessage());
            CountDownLatch more = new CountDownLatch(5);
            healthyRuns.set(more);
            await(more, "the healthy codelet to keep running after the failures");
            assertTrue(faulty.isRunning(), "the failing codelet's loop is alive");
            assertTrue(mind.isRunning());
            assertEquals(0, healthy.getFailureCount());
            assertTrue(mind.shutDown());
            String log = captured.toString(StandardCharsets.UTF_8);
            assertTrue(log.contains("'" + name + "'"), "the log names the codelet: " + log);
            assertTrue(log.contains("sensor unplugged"), log);
        } finally {
            System.setErr(originalErr);
        }
    }

    @Test
    void publishSubscribeRunsAfterAnInputChangesAndNotOtherwise() throws Exception {
        mind = new Mind();
        MemoryObject input = mind.createMemoryObject("INPUT", 0);
        AtomicReference<CountDownLatch> subscriberRan = new AtomicReference<>(new CountDownLatch(1));
        Probe subscriber = new Probe(unique("subscriber"), () -> subscriberRan.get().countDown());
        subscriber.setTimeStep(1); // were it periodic it would run about every millisecond
        subscriber.addInput(input);
        subscriber.setIsMemoryObserver(true);
        AtomicReference<CountDownLatch> ticks = new AtomicReference<>(new CountDownLatch(20));
        Probe ticker = new Probe(unique("ticker"), () -> ticks.get().countDown());
        ticker.setTimeStep(1);
        mind.insertCodelet(subscriber);
        mind.insertCodelet(ticker);
        mind.start();
        await(ticks.get(), "20 ticks");
        assertEquals(0, subscriber.procCount.get(), "no change, no run");
        input.setI(1);
        await(subscriberRan.get(), "the subscriber to run after the change");
        ticks.set(new CountDownLatch(20));
        await(ticks.get(), "20 more ticks");
        assertEquals(1, subscriber.procCount.get(), "one change, one run");
        subscriberRan.set(new CountDownLatch(1));
        input.setI(2);
        await(subscriberRan.get(), "the subscriber to run after the second change");
        assertTrue(mind.shutDown());
    }

    @Test
    void everyWriteToAnObservedMemoryIsOneRunNoneMerged() throws Exception {
        mind = new Mind();
        MemoryObject input = mind.createMemoryObject("INPUT", 0);
        CountDownLatch inFirstRun = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        CountDownLatch fourRuns = new CountDownLatch(4);
        Probe subscriber = new Probe(unique("subscriber"), () -> {
            inFirstRun.countDown();
            try {
                release.await(WAIT_S, TimeUnit.SECONDS); // the first run lasts until released
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            fourRuns.countDown();
        });
        subscriber.addInput(input);
        subscriber.setIsMemoryObserver(true);
        mind.insertCodelet(subscriber);
        mind.start();
        input.setI(1);
        await(inFirstRun, "the first run");
        input.setI(2); // three writes while the first run is still going on
        input.setI(3);
        input.setI(4);
        release.countDown();
        await(fourRuns, "one run per write");
        assertTrue(mind.shutDown());
        assertEquals(4, subscriber.procCount.get(), "4 writes, 4 runs");
    }

    @Test
    void writesBeforeStartAreServedOneRunEachOnceStarted() throws Exception {
        mind = new Mind();
        MemoryObject a = mind.createMemoryObject("A", 0);
        MemoryObject b = mind.createMemoryObject("B", 0);
        CountDownLatch runs = new CountDownLatch(3);
        Probe subscriber = new Probe(unique("subscriber"), runs::countDown);
        subscriber.setIsMemoryObserver(true);
        subscriber.addInput(a);
        subscriber.addBroadcast(b);
        mind.insertCodelet(subscriber);
        a.setI(1);
        b.setI(1);
        a.setI(2);
        assertEquals(0, subscriber.procCount.get(), "not started: no run yet");
        mind.start();
        await(runs, "the three writes to be served");
        assertTrue(mind.shutDown());
        assertEquals(3, subscriber.procCount.get());
    }

    @Test
    void aDisabledSubscriberWaitsAndRunsOnceReEnabled() throws Exception {
        mind = new Mind();
        MemoryObject input = mind.createMemoryObject("INPUT", 0);
        CountDownLatch ran = new CountDownLatch(1);
        Probe subscriber = new Probe(unique("subscriber"), ran::countDown);
        subscriber.setTimeStep(1);
        subscriber.addInput(input);
        subscriber.setIsMemoryObserver(true);
        subscriber.setEnabled(false);
        CountDownLatch ticks = new CountDownLatch(20);
        mind.insertCodelet(subscriber);
        mind.insertCodelet(ticking(unique("ticker"), 1, ticks));
        mind.start();
        input.setI(1); // pending while disabled
        await(ticks, "20 ticks");
        assertEquals(0, subscriber.procCount.get());
        subscriber.setEnabled(true);
        await(ran, "the re-enabled subscriber to serve its pending change");
        assertTrue(mind.shutDown());
    }

    @Test
    void aCodeletInsertedIntoARunningMindStarts() throws Exception {
        mind = new Mind();
        mind.insertCodelet(ticking(unique("first"), 5, new CountDownLatch(0)));
        mind.start();
        CountDownLatch late = new CountDownLatch(3);
        Probe p = ticking(unique("late"), 2, late);
        mind.insertCodelet(p);
        await(late, "the late codelet");
        assertTrue(mind.shutDown());
        assertFalse(p.isRunning());
    }

    @Test
    void aCodeletThatDoesNotLoopRunsOnceAndItsThreadEnds() throws Exception {
        mind = new Mind();
        CountDownLatch ran = new CountDownLatch(1);
        Probe once = ticking(unique("once"), 1, ran);
        once.setLoop(false);
        mind.insertCodelet(once);
        mind.start();
        await(ran, "the single run");
        assertTrue(once.join(WAIT_S * 1000));
        assertEquals(1, once.procCount.get());
        assertTrue(mind.shutDown());
    }

    @Test
    void aTimeStepOfZeroRunsContinuously() throws Exception {
        mind = new Mind();
        CountDownLatch runs = new CountDownLatch(200);
        Probe busy = ticking(unique("busy"), 0, runs);
        mind.insertCodelet(busy);
        mind.start();
        await(runs, "200 runs");
        assertTrue(mind.shutDown());
    }

    @Test
    void steppingIsRefusedWhileThreaded() throws Exception {
        mind = Mind.stepped(100);
        CountDownLatch ran = new CountDownLatch(1);
        mind.insertCodelet(ticking(unique("t"), 5, ran));
        mind.start();
        await(ran, "a run");
        assertThrows(IllegalStateException.class, mind::step);
        assertTrue(mind.shutDown());
        mind.step(); // stepping again after the shutdown
        assertEquals(1, mind.getCycleCount());
    }

    @Test
    void aStoppedCodeletCanBeStartedAgain() throws Exception {
        CountDownLatch first = new CountDownLatch(2);
        AtomicReference<CountDownLatch> latch = new AtomicReference<>(first);
        Probe p = new Probe(unique("again"), () -> latch.get().countDown());
        p.setTimeStep(2);
        p.start();
        await(first, "first runs");
        p.stop();
        assertTrue(p.join(WAIT_S * 1000));
        CountDownLatch second = new CountDownLatch(2);
        latch.set(second);
        p.start();
        await(second, "runs after the restart");
        p.stop();
        assertTrue(p.join(WAIT_S * 1000));
    }

    @Test
    void aRestartDuringARunLeavesOneLoop() throws Exception {
        CountDownLatch inFirstRun = new CountDownLatch(1);
        CountDownLatch releaseFirst = new CountDownLatch(1);
        AtomicReference<Thread> firstThread = new AtomicReference<>();
        AtomicReference<CountDownLatch> laterRuns = new AtomicReference<>(new CountDownLatch(0));
        Probe p = new Probe(unique("restarted"), () -> {
            if (firstThread.compareAndSet(null, Thread.currentThread())) {
                inFirstRun.countDown();
                while (releaseFirst.getCount() > 0) {
                    try {
                        releaseFirst.await(); // ignores the interrupt of stop(): still busy at the restart
                    } catch (InterruptedException e) {
                        // keep waiting
                    }
                }
            }
            laterRuns.get().countDown();
        });
        p.setTimeStep(1);
        p.start();
        await(inFirstRun, "the first run");
        p.stop();
        p.start(); // while the first thread is still inside proc
        CountDownLatch runs = new CountDownLatch(3);
        laterRuns.set(runs);
        await(runs, "runs of the new thread");
        releaseFirst.countDown();
        firstThread.get().join(WAIT_S * 1000);
        assertFalse(firstThread.get().isAlive(), "the old loop must end instead of running on beside the new one");
        assertTrue(p.isRunning(), "the restarted codelet keeps running");
        p.stop();
        assertTrue(p.join(WAIT_S * 1000));
    }
}
