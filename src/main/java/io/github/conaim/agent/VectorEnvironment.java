package io.github.conaim.agent;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntFunction;

/**
 * N {@link Environment}s stepped together on a fixed pool of threads, Gymnasium's vector
 * environment: {@link #step(int[])} takes one action per environment and returns every
 * environment's observation, reward, termination, truncation and information at once.
 *
 * <ul>
 *   <li><b>Building.</b> {@link #of(int, int, IntFunction)} calls the factory for 0 … N − 1, in
 *       that order, on the calling thread: environment i is {@code factory.apply(i)}, each with
 *       a body (and world) of its own, e.g.
 *       {@code i -> LearningAgent.builder(spec, SimOutsideCommunication.of(scene)).buildEnvironment(300)}.
 *       Every environment must have the same action and observation spaces.</li>
 *   <li><b>Seeds.</b> {@link #reset(long) reset(seed)} resets environment i with
 *       {@code seeds(seed, N)[i]}: the i-th {@code nextLong()} of {@code new SplittableRandom(seed)}
 *       ({@link #seeds}). {@link #reset()} calls every environment's seedless
 *       {@link Environment#reset()}, which continues that environment's own generator.</li>
 *   <li><b>Auto-reset, same step</b> (Gymnasium's {@code AutoresetMode.SAME_STEP}): when a step
 *       ends environment i's episode (terminated or truncated), the same {@code step} call resets
 *       it with its seedless {@link Environment#reset()} (the next seed of its generator). Then
 *       {@code observations().get(i)} and {@code infos().get(i)} are the new episode's first
 *       observation and information, the reward, terminated and truncated are those of the step
 *       that ended the episode, and that step's own observation and information are
 *       {@code finalObservations().get(i)} and {@code finalInfos().get(i)} (null for an environment
 *       whose episode goes on). Every environment is ready to step after every call.</li>
 *   <li><b>Determinism.</b> Each environment is stepped by exactly one thread at a time and
 *       touches only its own mind and body, so the results are bit-identical whatever the number
 *       of threads: the same factory, seeds and actions give the same observations, rewards and
 *       information with 1 thread or 8.</li>
 *   <li><b>Failures</b> are loud: an action array of the wrong length or an index outside the
 *       action space ({@link IllegalArgumentException}, before anything is stepped), stepping
 *       before a reset, after a failed step (until the next reset) or after {@link #close()}
 *       ({@link IllegalStateException}). An exception thrown by an environment is rethrown, the
 *       lowest index's first.</li>
 * </ul>
 * {@link #close()} shuts the pool down and closes the environments. The pool's threads are daemon
 * threads, so a vector environment left open does not keep the JVM alive. Its methods may be
 * called from any one thread at a time (they are synchronised).
 */
public final class VectorEnvironment implements AutoCloseable {

    /**
     * What {@link #step(int[])} returns, index i for environment i.
     *
     * @param observations      each environment's observation: after an episode ended, the next
     *                          episode's first
     * @param rewards           the step's rewards
     * @param terminated        whether the step ended the episode in a collision
     * @param truncated         whether the step reached the action limit without a collision
     * @param infos             the information that came with each observation
     * @param finalObservations the step's observation where it ended an episode, else null
     * @param finalInfos        the step's information where it ended an episode, else null
     */
    public record StepResult(List<Environment.Observation> observations, double[] rewards, boolean[] terminated,
            boolean[] truncated, List<Environment.Info> infos, List<Environment.Observation> finalObservations,
            List<Environment.Info> finalInfos) {

        /** Copies the arrays and the lists. */
        public StepResult {
            observations = List.copyOf(observations);
            rewards = rewards.clone();
            terminated = terminated.clone();
            truncated = truncated.clone();
            infos = List.copyOf(infos);
            finalObservations = Collections.unmodifiableList(new ArrayList<>(finalObservations));
            finalInfos = Collections.unmodifiableList(new ArrayList<>(finalInfos));
        }

        @Override
        public double[] rewards() {
            return rewards.clone();
        }

        @Override
        public boolean[] terminated() {
            return terminated.clone();
        }

        @Override
        public boolean[] truncated() {
            return truncated.clone();
        }

        /** @return how many environments there are */
        public int size() {
            return rewards.length;
        }

        /** @return environment i's reward */
        public double reward(int i) {
            return rewards[i];
        }

        /** @return whether the step ended environment i's episode (it was reset in the same step) */
        public boolean done(int i) {
            return terminated[i] || truncated[i];
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof StepResult r && observations.equals(r.observations) && Arrays.equals(rewards, r.rewards)
                    && Arrays.equals(terminated, r.terminated) && Arrays.equals(truncated, r.truncated)
                    && infos.equals(r.infos) && finalObservations.equals(r.finalObservations)
                    && finalInfos.equals(r.finalInfos);
        }

        @Override
        public int hashCode() {
            return Objects.hash(observations, Arrays.hashCode(rewards), Arrays.hashCode(terminated),
                    Arrays.hashCode(truncated), infos, finalObservations, finalInfos);
        }

        @Override
        public String toString() {
            return "StepResult[rewards=" + Arrays.toString(rewards) + ", terminated=" + Arrays.toString(terminated)
                    + ", truncated=" + Arrays.toString(truncated) + ", infos=" + infos + "]";
        }
    }

    /**
     * What {@link #reset} returns, index i for environment i.
     *
     * @param observations each environment's first observation
     * @param infos        the information that came with it
     */
    public record Reset(List<Environment.Observation> observations, List<Environment.Info> infos) {

        /** Copies the lists. */
        public Reset {
            observations = List.copyOf(observations);
            infos = List.copyOf(infos);
        }
    }

    private final List<Environment> environments;
    private final int threads;
    private final ExecutorService pool;
    private final int[][] chunks;
    private boolean ready;
    private boolean failed;
    private boolean closed;

    private VectorEnvironment(List<Environment> environments, int threads) {
        this.environments = environments;
        this.threads = threads;
        int n = environments.size();
        int tasks = Math.min(threads, n);
        this.chunks = new int[tasks][];
        for (int t = 0; t < tasks; t++) {
            int from = t * n / tasks;
            int to = (t + 1) * n / tasks;
            chunks[t] = new int[] {from, to};
        }
        AtomicInteger count = new AtomicInteger();
        ThreadFactory daemons = r -> {
            Thread th = new Thread(r, "conaim-vector-env-" + count.getAndIncrement());
            th.setDaemon(true);
            return th;
        };
        this.pool = Executors.newFixedThreadPool(threads, daemons);
    }

    /**
     * @param count   how many environments, at least 1
     * @param factory environment i for i = 0 … count − 1, each with its own body
     * @return a vector environment on {@link #defaultThreads(int) defaultThreads(count)} threads
     * @throws IllegalArgumentException as {@link #of(int, int, IntFunction)}
     */
    public static VectorEnvironment of(int count, IntFunction<Environment> factory) {
        return of(count, defaultThreads(count), factory);
    }

    /**
     * Builds the environments, {@code factory.apply(0)} first, on the calling thread, then the pool.
     *
     * @param count   how many environments, at least 1
     * @param threads the pool's size, at least 1 (more than {@code count} leaves threads idle)
     * @param factory environment i for i = 0 … count − 1, each with its own body
     * @return the vector environment, to {@link #reset} before stepping
     * @throws IllegalArgumentException if count or threads is below 1, the factory returns null, an
     *                                  environment twice, two environments on one body, a closed
     *                                  environment, or environments whose spaces differ
     */
    public static VectorEnvironment of(int count, int threads, IntFunction<Environment> factory) {
        if (count < 1) {
            throw new IllegalArgumentException("a vector environment needs at least one environment, got " + count);
        }
        if (threads < 1) {
            throw new IllegalArgumentException("a vector environment needs at least one thread, got " + threads);
        }
        Objects.requireNonNull(factory, "factory");
        List<Environment> envs = new ArrayList<>(count);
        Map<Object, Integer> seen = new IdentityHashMap<>();
        for (int i = 0; i < count; i++) {
            Environment e = factory.apply(i);
            if (e == null) {
                throw new IllegalArgumentException("the factory returned null for environment " + i);
            }
            if (e.isClosed()) {
                throw new IllegalArgumentException("the factory returned a closed environment for environment " + i);
            }
            Integer same = seen.put(e, i);
            if (same != null) {
                throw new IllegalArgumentException("the factory returned one environment for " + same + " and " + i);
            }
            Integer shared = seen.put(e.body(), i);
            if (shared != null) {
                throw new IllegalArgumentException("environments " + shared + " and " + i + " share one body: each"
                        + " environment needs its own");
            }
            if (i > 0) {
                Environment first = envs.get(0);
                if (!e.actionSpace().equals(first.actionSpace())) {
                    throw new IllegalArgumentException("environment " + i + "'s actions " + e.actionSpace().names()
                            + " differ from environment 0's " + first.actionSpace().names());
                }
                if (!e.observationSpace().equals(first.observationSpace())) {
                    throw new IllegalArgumentException("environment " + i + "'s observation space "
                            + e.observationSpace() + " differs from environment 0's " + first.observationSpace());
                }
            }
            envs.add(e);
        }
        return new VectorEnvironment(List.copyOf(envs), threads);
    }

    /** @return {@code min(count, availableProcessors)}, the default pool size */
    public static int defaultThreads(int count) {
        return Math.max(1, Math.min(count, Runtime.getRuntime().availableProcessors()));
    }

    /**
     * The seeds {@link #reset(long)} gives the environments.
     *
     * @param seed  the vector environment's seed
     * @param count how many environments
     * @return seed i is the i-th {@code nextLong()} of {@code new SplittableRandom(seed)}
     */
    public static long[] seeds(long seed, int count) {
        SplittableRandom r = new SplittableRandom(seed);
        long[] out = new long[count];
        for (int i = 0; i < count; i++) {
            out[i] = r.nextLong();
        }
        return out;
    }

    /** @return how many environments there are */
    public int size() {
        return environments.size();
    }

    /** @return the pool's size */
    public int threads() {
        return threads;
    }

    /** @return every environment's action space (they are equal) */
    public ActionSpace actionSpace() {
        return environments.get(0).actionSpace();
    }

    /** @return every environment's observation space (they are equal), one environment's observation */
    public ObservationSpace observationSpace() {
        return environments.get(0).observationSpace();
    }

    /**
     * Resets environment i with {@code seeds(seed, size())[i]} (see {@link #seeds}), each on the pool.
     *
     * @param seed the vector environment's seed
     * @return every environment's first observation
     * @throws IllegalStateException after {@link #close()}
     */
    public synchronized Reset reset(long seed) {
        requireNotClosed("reset");
        long[] s = seeds(seed, size());
        return reset(i -> environments.get(i).reset(s[i]));
    }

    /**
     * Resets every environment with its seedless {@link Environment#reset()}: the next seed of its
     * own generator (seeded by the last {@link #reset(long)}, or {@link Environment#DEFAULT_SEED}).
     *
     * @return every environment's first observation
     * @throws IllegalStateException after {@link #close()}
     */
    public synchronized Reset reset() {
        requireNotClosed("reset");
        return reset(i -> environments.get(i).reset());
    }

    private Reset reset(IntFunction<Environment.Reset> how) {
        int n = size();
        Environment.Observation[] obs = new Environment.Observation[n];
        Environment.Info[] infos = new Environment.Info[n];
        ready = false;
        failed = false;
        run(i -> {
            Environment.Reset r = how.apply(i);
            obs[i] = r.observation();
            infos[i] = r.info();
        });
        ready = true;
        return new Reset(Arrays.asList(obs), Arrays.asList(infos));
    }

    /**
     * Steps environment i with action index {@code actions[i]}, every environment on the pool, and
     * resets those whose episode ended (same-step auto-reset, see the class comment).
     *
     * @param actions one action index per environment, each in {@link #actionSpace()}
     * @return every environment's outcome
     * @throws IllegalArgumentException if the array's length is not {@link #size()} or an index is
     *                                  outside the action space (nothing is stepped)
     * @throws IllegalStateException    before the first reset, after a failed step until the next
     *                                  reset, or after {@link #close()}
     */
    public synchronized StepResult step(int[] actions) {
        requireNotClosed("step");
        Objects.requireNonNull(actions, "actions");
        int n = size();
        if (actions.length != n) {
            throw new IllegalArgumentException("step needs one action per environment: " + n + ", got "
                    + actions.length);
        }
        ActionSpace space = actionSpace();
        for (int i = 0; i < n; i++) {
            if (!space.contains(actions[i])) {
                throw new IllegalArgumentException("environment " + i + "'s action " + actions[i] + " is outside 0 … "
                        + (space.size() - 1) + " " + space.names());
            }
        }
        if (failed) {
            throw new IllegalStateException("a previous step failed and left the environments in an unknown"
                    + " state: call reset(seed) or reset()");
        }
        if (!ready) {
            throw new IllegalStateException("call reset(seed) or reset() before step");
        }
        Environment.Observation[] obs = new Environment.Observation[n];
        Environment.Info[] infos = new Environment.Info[n];
        Environment.Observation[] finalObs = new Environment.Observation[n];
        Environment.Info[] finalInfos = new Environment.Info[n];
        double[] rewards = new double[n];
        boolean[] terminated = new boolean[n];
        boolean[] truncated = new boolean[n];
        int[] a = actions.clone();
        failed = true;
        run(i -> {
            Environment e = environments.get(i);
            Environment.StepResult r = e.step(a[i]);
            rewards[i] = r.reward();
            terminated[i] = r.terminated();
            truncated[i] = r.truncated();
            if (r.done()) {
                finalObs[i] = r.observation();
                finalInfos[i] = r.info();
                Environment.Reset next = e.reset();
                obs[i] = next.observation();
                infos[i] = next.info();
            } else {
                obs[i] = r.observation();
                infos[i] = r.info();
            }
        });
        failed = false;
        return new StepResult(Arrays.asList(obs), rewards, terminated, truncated, Arrays.asList(infos),
                Arrays.asList(finalObs), Arrays.asList(finalInfos));
    }

    /**
     * @param i an environment's index
     * @return {@link Environment#render()} of environment i
     */
    public synchronized BufferedImage render(int i) {
        requireNotClosed("render");
        return environments.get(i).render();
    }

    /**
     * @param i    an environment's index
     * @param file where to write the PNG
     * @return {@link Environment#render(Path)} of environment i
     */
    public synchronized Path render(int i, Path file) {
        requireNotClosed("render");
        return environments.get(i).render(file);
    }

    /**
     * Shuts the pool down and closes every environment; idempotent. Reset, step and render throw an
     * {@link IllegalStateException} after it.
     */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        pool.shutdownNow();
        for (Environment e : environments) {
            e.close();
        }
        try { // no task runs between calls: the idle threads end at once
            pool.awaitTermination(1, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** @return whether the pool's threads have all ended (after {@link #close()}) */
    boolean poolTerminated() {
        return pool.isTerminated();
    }

    /** @return whether {@link #close()} has been called */
    public synchronized boolean isClosed() {
        return closed;
    }

    /** Runs {@code work} for every index, chunk by chunk on the pool, and rethrows the lowest index's failure. */
    private void run(IndexWork work) {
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

    private void requireNotClosed(String what) {
        if (closed) {
            throw new IllegalStateException("cannot " + what + ": the vector environment is closed");
        }
    }

    @FunctionalInterface
    private interface IndexWork {
        void run(int i);
    }
}
