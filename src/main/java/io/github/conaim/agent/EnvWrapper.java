package io.github.conaim.agent;

import java.util.Objects;
import java.util.SplittableRandom;

/**
 * The base of a wrapper, Gymnasium's {@code Wrapper}: every method passes to the wrapped
 * {@link Env}; a wrapper overrides what it changes. {@link ObservationWrapper},
 * {@link RewardWrapper} and {@link ActionWrapper} change one thing each; {@link TimeLimit},
 * {@link RecordEpisodeStatistics} and {@link NoveltyBonus} are built on them. Wrappers compose:
 * {@code new RecordEpisodeStatistics(new TimeLimit(env, 200))}.
 */
public abstract class EnvWrapper implements Env {

    /** The wrapped environment. */
    protected final Env env;

    /**
     * @param env the environment to wrap, not closed
     * @throws IllegalArgumentException if it is closed
     */
    protected EnvWrapper(Env env) {
        this.env = Objects.requireNonNull(env, "env");
        if (env.isClosed()) {
            throw new IllegalArgumentException("cannot wrap a closed environment");
        }
    }

    /** @return the environment this wrapper wraps */
    public Env inner() {
        return env;
    }

    @Override
    public Environment.Reset reset(long seed) {
        return env.reset(seed);
    }

    @Override
    public Environment.Reset reset() {
        return env.reset();
    }

    @Override
    public Environment.StepResult step(int action) {
        return env.step(action);
    }

    @Override
    public ObservationSpace observationSpace() {
        return env.observationSpace();
    }

    @Override
    public ActionSpace actionSpace() {
        return env.actionSpace();
    }

    @Override
    public EnvSpec envSpec() {
        return env.envSpec();
    }

    @Override
    public SplittableRandom random() {
        return env.random();
    }

    @Override
    public Environment unwrapped() {
        return env.unwrapped();
    }

    @Override
    public boolean isClosed() {
        return env.isClosed();
    }

    @Override
    public void close() {
        env.close();
    }

    @Override
    public String toString() {
        return getClass().getSimpleName() + "<" + env + ">";
    }
}
