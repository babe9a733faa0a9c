package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * A codelet that keeps failing in threaded mode: the count stays exact while the log gets the
 * first failure and then at most one summary line per second. The time source is a counter
 * driven by the test, so that no assertion depends on how fast the machine is.
 */
class CodeletFailureLogTest {

    private static final long SECOND = TimeUnit.SECONDS.toNanos(1);

    private static final class Failing extends Codelet {
        final int failures;
        final AtomicInteger runs = new AtomicInteger();
        final CountDownLatch done = new CountDownLatch(1);

        Failing(int failures) {
            this.failures = failures;
            setName("failing");
            setTimeStep(0);
        }

        @Override
        public void accessMemoryObjects() { }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            int n = runs.incrementAndGet();
            if (n <= failures) {
                throw new IllegalStateException("boom " + n);
            }
            done.countDown();
        }
    }

    @Test
    void firstFailureThenOneSummaryPerSecond() {
        Failing c = new Failing(0);
        AtomicLong now = new AtomicLong(5 * SECOND);
        List<String> lines = new CopyOnWriteArrayList<>();
        c.failureLog().redirect(now::get, lines::add);

        c.recordFailure(new IllegalStateException("first"));
        assertEquals(1, lines.size());
        assertTrue(lines.get(0).contains("'failing' threw and keeps running") && lines.get(0).contains("first"),
                lines.get(0));
        for (int k = 0; k < 9; k++) { // 9 more within the same second: nothing logged
            now.addAndGet(SECOND / 10);
            c.recordFailure(new IllegalStateException("again " + k));
        }
        assertEquals(1, lines.size());
        now.addAndGet(SECOND / 10); // t = first + 1 s: the summary of the 10 since then
        c.recordFailure(new IllegalStateException("tenth"));
        assertEquals(2, lines.size());
        assertTrue(lines.get(1).contains("threw 10 more time(s) (11 in all)"), lines.get(1));
        assertTrue(lines.get(1).contains("tenth"), lines.get(1));
        now.addAndGet(SECOND / 2);
        c.recordFailure(new IllegalStateException("held back"));
        assertEquals(2, lines.size(), "half a second after a summary: held back");
        c.failureLog().flush("failing");
        assertEquals(3, lines.size());
        assertTrue(lines.get(2).contains("threw 1 more time(s)") && lines.get(2).contains("held back"), lines.get(2));
        c.failureLog().flush("failing");
        assertEquals(3, lines.size(), "nothing left to flush");
        assertEquals(12, c.getFailureCount());
    }

    @Test
    @Timeout(value = 30, unit = TimeUnit.SECONDS)
    void threadedCountIsExactAndTheLogIsTwoLines() throws Exception {
        Failing c = new Failing(2000);
        List<String> lines = new CopyOnWriteArrayList<>();
        c.failureLog().redirect(() -> 0L, lines::add); // time stands still: no summary before the end
        c.start();
        assertTrue(c.done.await(20, TimeUnit.SECONDS), "the codelet stopped failing after 2000 runs");
        c.stop();
        assertTrue(c.join(5000));
        assertEquals(2000, c.getFailureCount());
        assertEquals("boom 2000", c.getLastFailure().getMessage());
        assertEquals(2, lines.size(), String.valueOf(lines));
        assertTrue(lines.get(0).contains("boom 1"), lines.get(0));
        assertTrue(lines.get(1).contains("threw 1999 more time(s)") && lines.get(1).contains("boom 2000"), lines.get(1));
    }
}
