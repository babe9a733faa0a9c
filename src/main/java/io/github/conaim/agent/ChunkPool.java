package io.github.conaim.agent;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The thread pool of a {@link VectorEnvironment}: indices 0 … n − 1 split into at most
 * {@code threads} contiguous chunks, one task each, on daemon threads; {@link #run} waits for all
 * and rethrows the lowest chunk's failure.
 */
final class ChunkPool {

    /** Work on one index. */
    @FunctionalInterface
    interface IndexWork {
        void run(int i);
    }

    private final ExecutorService pool;
    private final int[][] chunks;

    ChunkPool(int threads, int n) {
        int tasks = Math.min(threads, n);
        this.chunks = new int[tasks][];
        for (int t = 0; t < tasks; t++) {
            chunks[t] = new int[] {t * n / tasks, (t + 1) * n / tasks};
        }
        AtomicInteger count = new AtomicInteger();
        ThreadFactory daemons = r -> {
            Thread th = new Thread(r, "conaim-vector-env-" + count.getAndIncrement());
            th.setDaemon(true);
            return th;
        };
        this.pool = Executors.newFixedThreadPool(threads, daemons);
    }

    /** Runs {@code work} for every index, chunk by chunk on the pool, and rethrows the lowest index's failure. */
    void run(IndexWork work) {
        List<Callable<Void>> tasks = new ArrayList<>(chunks.length);
        for (int[] c : chunks) {
            tasks.add(() -> {
                for (int i = c[0]; i < c[1]; i++) {
                    work.run(i);
                }
                return null;
            });
        }
        List<Future<Void>> done;
        try {
            done = pool.invokeAll(tasks);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while the environments stepped", e);
        }
        for (Future<Void> f : done) {
            try {
                f.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while the environments stepped", e);
            } catch (ExecutionException e) {
                Throwable cause = e.getCause();
                if (cause instanceof RuntimeException r) {
                    throw r;
                }
                if (cause instanceof Error err) {
                    throw err;
                }
                throw new IllegalStateException("an environment failed", cause);
            }
        }
    }

    void shutdownNow() {
        pool.shutdownNow();
    }

    /** Waits up to a second for the idle threads to end (no task runs between calls). */
    void awaitTermination() {
        try {
            pool.awaitTermination(1, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    boolean isTerminated() {
        return pool.isTerminated();
    }
}
