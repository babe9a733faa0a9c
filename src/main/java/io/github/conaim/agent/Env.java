package io.github.conaim.agent;

import java.util.Map;
import java.util.SplittableRandom;

/**
 * What a learner steps, Gymnasium's {@code Env}: an {@link Environment} or a {@link EnvWrapper}
 * around one. {@link VectorEnvironment} steps any of them.
 */
public interface Env extends AutoCloseable {

    /**
     * @param seed the seed of the start
     * @return the first observation and its information
     * @see Environment#reset(long)
     */
    Environment.Reset reset(long seed);

    /**
     * @return the first observation of an episode started with the next seed
     * @see Environment#reset()
     */
    Environment.Reset reset();

    /**
     * @param action an index of {@link #actionSpace()}
     * @return the observation, reward and end of the step
     * @see Environment#step(int)
     */
    Environment.StepResult step(int action);

    /** @return what each observation holds */
    ObservationSpace observationSpace();

    /** @return the action indices {@link #step} takes */
    ActionSpace actionSpace();

    /** @return what the environment was made as */
    EnvSpec envSpec();

    /** @return Gymnasium's {@code metadata}: by default the {@link #envSpec()}'s */
    default Map<String, Object> metadata() {
        return envSpec().metadata();
    }

    /** @return the environment's seeded generator ({@link Environment#random()}) */
    SplittableRandom random();

    /** @return the innermost environment, without wrappers */
    Environment unwrapped();

    /** @return whether {@link #close()} has been called */
    boolean isClosed();

    /** Closes the environment (and what it wraps); idempotent. */
    @Override
    void close();
}
