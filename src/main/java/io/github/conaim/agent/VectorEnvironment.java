package io.github.conaim.agent;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.SplittableRandom;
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
 *   <li><b>Auto-reset</b> ({@link AutoReset}, Gymnasium's {@code AutoresetMode}, declared in
 *       {@link #metadata()} under {@code autoreset_mode}): what a step does to an environment
 *       whose episode ended: {@link AutoReset#SAME_STEP} (the default), {@link AutoReset#NEXT_STEP}
 *       (Gymnasium 1.x's default) or {@link AutoReset#DISABLED} ({@link #reset(boolean[])} with a
 *       mask then resets the ended ones); the enum says what each returns.</li>
 *   <li><b>Batched arrays.</b> {@link #stepInto(int[], VectorBatch)} and {@link #resetInto} write every
 *       environment's flattened observation ({@link ObservationSpace#flat()}'s layout), reward,
 *       terminated and truncated into the arrays of a {@link VectorBatch} the caller keeps and reuses:
 *       no result objects per step.</li>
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
 * {@link #close()} shuts the pool down and closes the environments; a factory that throws, or
 * environments refused by the checks of {@link #of(int, int, AutoReset, IntFunction)}, close the
 * environments already built. The pool's threads are daemon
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

    private final List<Env> environments;
    private final int threads;
    private final AutoReset autoReset;
    private final VectorSlots slots;
    private final ChunkPool pool;
    private boolean ready;
    private boolean failed;
    private boolean closed;

    private VectorEnvironment(List<Env> environments, int threads, AutoReset autoReset) {
        this.environments = environments;
        this.threads = threads;
        this.autoReset = autoReset;
        int n = environments.size();
        this.slots = new VectorSlots(environments, autoReset);
        this.pool = new ChunkPool(threads, n);
    }

    /**
     * @param count   how many environments, at least 1
     * @param factory environment i for i = 0 … count − 1, each with its own body
     * @return a vector environment on {@link #defaultThreads(int) defaultThreads(count)} threads
     * @throws IllegalArgumentException as {@link #of(int, int, IntFunction)}
     */
    public static VectorEnvironment of(int count, IntFunction<? extends Env> factory) {
        return of(count, defaultThreads(count), factory);
    }

    /**
     * {@code of(count, threads, AutoReset.DEFAULT, factory)}: same-step auto-reset.
     *
     * @return the vector environment, to {@link #reset} before stepping
     * @throws IllegalArgumentException as {@link #of(int, int, AutoReset, IntFunction)}
     */
    public static VectorEnvironment of(int count, int threads, IntFunction<? extends Env> factory) {
        return of(count, threads, AutoReset.DEFAULT, factory);
    }

    /**
     * Builds the environments, {@code factory.apply(0)} first, on the calling thread, then the pool.
     * When the factory throws or an environment is refused, the environments already built (and the
     * refused one) are closed before the exception leaves.
     *
     * @param count     how many environments, at least 1
     * @param threads   the pool's size, at least 1 (more than {@code count} leaves threads idle)
     * @param autoReset what a step does to an environment whose episode ended
     * @param factory   environment i for i = 0 … count − 1, each with its own body (an
     *                  {@link Environment} or a wrapper around one)
     * @return the vector environment, to {@link #reset} before stepping
     * @throws IllegalArgumentException if count or threads is below 1, the factory returns null, an
     *                                  environment twice, two environments on one body, a closed
     *                                  environment, or environments whose spaces differ
     */
    public static VectorEnvironment of(int count, int threads, AutoReset autoReset,
            IntFunction<? extends Env> factory) {
        if (count < 1) {
            throw new IllegalArgumentException("a vector environment needs at least one environment, got " + count);
        }
        if (threads < 1) {
            throw new IllegalArgumentException("a vector environment needs at least one thread, got " + threads);
        }
        Objects.requireNonNull(autoReset, "autoReset");
        Objects.requireNonNull(factory, "factory");
        List<Env> envs = VectorBuild.build(count, factory);
        return new VectorEnvironment(List.copyOf(envs), threads, autoReset);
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
     * @throws IllegalArgumentException if {@code count} is negative
     */
    public static long[] seeds(long seed, int count) {
        if (count < 0) {
            throw new IllegalArgumentException("count must not be negative, got " + count);
        }
        SplittableRandom r = new SplittableRandom(seed);
        long[] out = new long[count];
        for (int i = 0; i < count; i++) {
            out[i] = r.nextLong();
        }
        return out;
    }

    private void requireIndex(int i) {
        if (i < 0 || i >= environments.size()) {
            throw new IllegalArgumentException("environment " + i + " does not exist: the indices are 0 to "
                    + (environments.size() - 1));
        }
    }

    /** @return how many environments there are */
    public int size() {
        return environments.size();
    }

    /** @return the pool's size */
    public int threads() {
        return threads;
    }

    /** @return what a step does to an environment whose episode ended */
    public AutoReset autoReset() {
        return autoReset;
    }

    /**
     * @return environment 0's {@link Env#metadata()} and {@code autoreset_mode}, the
     *         {@link AutoReset}'s name (Gymnasium's vector metadata)
     */
    public Map<String, Object> metadata() {
        Map<String, Object> m = new java.util.LinkedHashMap<>(environments.get(0).metadata());
        m.put("autoreset_mode", autoReset.name());
        return Collections.unmodifiableMap(m);
    }

    /** @return a new {@link VectorBatch} of this vector's size and flattened observation length */
    public VectorBatch newBatch() {
        return new VectorBatch(size(), observationSpace().flat().size());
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
        return reset(all(), i -> environments.get(i).reset(s[i]));
    }

    /**
     * Resets every environment with its seedless {@link Env#reset()}: the next seed of its
     * own generator (seeded by the last {@link #reset(long)}, or {@link Environment#DEFAULT_SEED}).
     *
     * @return every environment's first observation
     * @throws IllegalStateException after {@link #close()}
     */
    public synchronized Reset reset() {
        requireNotClosed("reset");
        return reset(all(), i -> environments.get(i).reset());
    }

    /**
     * Resets the environments {@code mask} selects with their seedless reset, Gymnasium's
     * {@code reset(options={"reset_mask": mask})}; the others keep their episode. Before the
     * first whole reset, every environment must be selected.
     *
     * @param mask one flag per environment
     * @return the first observation of each reset environment, the last observation of the others
     * @throws IllegalArgumentException if the mask's length is not {@link #size()}
     * @throws IllegalStateException    after {@link #close()}, or when an environment never reset is
     *                                  left out
     */
    public synchronized Reset reset(boolean[] mask) {
        requireNotClosed("reset");
        return reset(checked(mask), i -> environments.get(i).reset());
    }

    /**
     * Resets the environments {@code mask} selects, environment i with {@code seeds(seed, size())[i]};
     * the others keep their episode.
     *
     * @param seed the vector environment's seed
     * @param mask one flag per environment
     * @return as {@link #reset(boolean[])}
     * @throws IllegalArgumentException as {@link #reset(boolean[])}
     * @throws IllegalStateException    as {@link #reset(boolean[])}
     */
    public synchronized Reset reset(long seed, boolean[] mask) {
        requireNotClosed("reset");
        long[] s = seeds(seed, size());
        return reset(checked(mask), i -> environments.get(i).reset(s[i]));
    }

    private boolean[] all() {
        boolean[] m = new boolean[size()];
        Arrays.fill(m, true);
        return m;
    }

    private boolean[] checked(boolean[] mask) {
        Objects.requireNonNull(mask, "mask");
        if (mask.length != size()) {
            throw new IllegalArgumentException("the reset mask needs one flag per environment: " + size() + ", got "
                    + mask.length);
        }
        for (int i = 0; i < mask.length; i++) {
            if (!mask[i] && (!ready || failed)) {
                throw new IllegalStateException("environment " + i + " has not been reset since "
                        + (failed ? "a step failed" : "it was built or a reset failed") + ": the mask must select it");
            }
        }
        return mask.clone();
    }

    private Reset reset(boolean[] mask, IntFunction<Environment.Reset> how) {
        failed = false;
        ready = false;
        pool.run(i -> {
            if (mask[i]) {
                slots.started(i, how.apply(i));
            }
        });
        ready = true;
        return new Reset(slots.observations(), slots.infos());
    }

    /**
     * Resets every environment as {@link #reset(long)} does and writes each flattened first
     * observation into row i of {@code batch}'s observations (rewards 0, nothing terminated,
     * truncated or final).
     *
     * @param seed  the vector environment's seed
     * @param batch the arrays to write, of this vector's size
     * @throws IllegalArgumentException if the batch's size or observation length differ
     * @throws IllegalStateException    after {@link #close()}
     */
    public synchronized void resetInto(long seed, VectorBatch batch) {
        requireBatch(batch);
        reset(seed);
        ObservationSpace space = observationSpace();
        List<Environment.Observation> first = slots.observations();
        for (int i = 0; i < size(); i++) {
            space.flatten(first.get(i), batch.observations[i], 0);
            batch.rewards[i] = 0;
            batch.terminated[i] = false;
            batch.truncated[i] = false;
            batch.hasFinal[i] = false;
        }
    }

    private void requireBatch(VectorBatch batch) {
        Objects.requireNonNull(batch, "batch");
        int flat = observationSpace().flat().size();
        if (batch.size() != size() || batch.observations[0].length != flat) {
            throw new IllegalArgumentException("the batch holds " + batch.size() + " observations of "
                    + batch.observations[0].length + " values; this vector has " + size() + " of " + flat);
        }
    }

    /**
     * Steps environment i with action index {@code actions[i]}, every environment on the pool, and
     * resets those whose episode ended as the {@link AutoReset} mode says (see the class comment).
     *
     * @param actions one action index per environment, each in {@link #actionSpace()}
     * @return every environment's outcome
     * @throws IllegalArgumentException if the array's length is not {@link #size()} or an index is
     *                                  outside the action space (nothing is stepped)
     * @throws IllegalStateException    before the first reset, after a failed step until the next
     *                                  reset, after {@link #close()}, or, with auto-reset
     *                                  {@link AutoReset#DISABLED}, for an environment whose episode
     *                                  ended and was not reset (nothing is stepped)
     */
    public synchronized StepResult step(int[] actions) {
        int[] a = checkStep(actions);
        int n = size();
        Environment.Observation[] finalObs = new Environment.Observation[n];
        Environment.Info[] finalInfos = new Environment.Info[n];
        double[] rewards = new double[n];
        boolean[] terminated = new boolean[n];
        boolean[] truncated = new boolean[n];
        failed = true;
        pool.run(i -> {
            Environment.StepResult r = slots.step(i, a[i]);
            rewards[i] = r.reward();
            terminated[i] = r.terminated();
            truncated[i] = r.truncated();
            if (r.done() && autoReset == AutoReset.SAME_STEP) {
                finalObs[i] = r.observation();
                finalInfos[i] = r.info();
            }
        });
        failed = false;
        return new StepResult(slots.observations(), rewards, terminated, truncated, slots.infos(),
                Arrays.asList(finalObs), Arrays.asList(finalInfos));
    }

    /**
     * Steps as {@link #step(int[])} does and writes the outcome into {@code batch}'s arrays, row i
     * for environment i: the flattened observation, reward, terminated, truncated and, in
     * {@link AutoReset#SAME_STEP} mode, the ending step's flattened observation where
     * {@link VectorBatch#hasFinal()}. The same calls give the same numbers as {@link #step(int[])}.
     *
     * @param actions one action index per environment
     * @param batch   the arrays to overwrite, of this vector's size
     * @throws IllegalArgumentException as {@link #step(int[])}, or if the batch does not fit
     * @throws IllegalStateException    as {@link #step(int[])}
     */
    public synchronized void stepInto(int[] actions, VectorBatch batch) {
        requireBatch(batch);
        int[] a = checkStep(actions);
        ObservationSpace space = observationSpace();
        failed = true;
        pool.run(i -> slots.stepInto(i, a[i], space, batch));
        failed = false;
    }

    private int[] checkStep(int[] actions) {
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
        if (autoReset == AutoReset.DISABLED) {
            for (int i = 0; i < n; i++) {
                if (slots.ended(i)) {
                    throw new IllegalStateException("environment " + i + "'s episode is over and auto-reset is"
                            + " disabled: reset it first, e.g. reset(mask)");
                }
            }
        }
        return actions.clone();
    }

    /**
     * @param i an environment's index
     * @return {@link Environment#render()} of environment i
     */
    public synchronized BufferedImage render(int i) {
        requireNotClosed("render");
        requireIndex(i);
        return environments.get(i).unwrapped().render();
    }

    /**
     * @param i    an environment's index
     * @param file where to write the PNG
     * @return {@link Environment#render(Path)} of environment i
     */
    public synchronized Path render(int i, Path file) {
        requireNotClosed("render");
        requireIndex(i);
        return environments.get(i).unwrapped().render(file);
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
        for (Env e : environments) {
            e.close();
        }
        pool.awaitTermination();
    }

    /** @return whether the pool's threads have all ended (after {@link #close()}) */
    boolean poolTerminated() {
        return pool.isTerminated();
    }

    /** @return whether {@link #close()} has been called */
    public synchronized boolean isClosed() {
        return closed;
    }

    private void requireNotClosed(String what) {
        if (closed) {
            throw new IllegalStateException("cannot " + what + ": the vector environment is closed");
        }
    }
}
