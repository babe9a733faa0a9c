package io.github.conaim.experiment.study;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/** Runs a batch's jobs on a fixed pool of daemon threads; the first failure stops the others. */
final class JobPool {

    private JobPool() {
    }

    /**
     * @param tasks   the jobs, in order
     * @param threads at most this many at once (at least one thread, at most one per job)
     * @param name    the threads' name
     * @return each job's result, in the jobs' order (null where a job returned null)
     * @throws RuntimeException     the first failing job's own exception, in the jobs' order
     * @throws InterruptedException when interrupted while waiting
     */
    static <T> List<T> runAll(List<Callable<T>> tasks, int threads, String name) throws InterruptedException {
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, Math.max(1, tasks.size())), r -> {
            Thread t = new Thread(r, name);
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<T>> futures = new ArrayList<>();
            for (Callable<T> task : tasks) {
                futures.add(pool.submit(task));
            }
            List<T> results = new ArrayList<>();
            for (Future<T> f : futures) {
                try {
                    results.add(f.get());
                } catch (ExecutionException e) {
                    pool.shutdownNow();
                    Throwable c = e.getCause();
                    if (c instanceof RuntimeException re) {
                        throw re;
                    }
                    throw new IllegalStateException(c);
                }
            }
            return results;
        } finally {
            pool.shutdownNow();
        }
    }
}
