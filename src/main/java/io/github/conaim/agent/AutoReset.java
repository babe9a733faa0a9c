package io.github.conaim.agent;

/**
 * What a {@link VectorEnvironment}'s step does to environment i when the step before it, or this
 * one, ended i's episode (terminated or truncated): Gymnasium 1.x's {@code AutoresetMode}.
 * <ul>
 *   <li>{@link #SAME_STEP}: the same {@code step} call resets it with its seedless
 *       {@link Env#reset()} (the next seed of its generator). Then {@code observations().get(i)} and
 *       {@code infos().get(i)} are the new episode's first observation and information, the reward,
 *       terminated and truncated are those of the step that ended the episode, and that step's own
 *       observation and information are {@code finalObservations().get(i)} and
 *       {@code finalInfos().get(i)} (null for an environment whose episode goes on).</li>
 *   <li>{@link #NEXT_STEP}: the step that ends the episode returns its own observation, reward,
 *       terminated or truncated and information; the next {@code step} call ignores i's action,
 *       resets i with its seedless reset and returns the first observation and information,
 *       reward 0, terminated and truncated false. No final observations.</li>
 *   <li>{@link #DISABLED}: nothing is reset; stepping an environment whose episode ended throws
 *       until it is reset, e.g. by {@link VectorEnvironment#reset(boolean[])} with a mask of the
 *       ended ones (Gymnasium's {@code reset_mask}).</li>
 * </ul>
 */
public enum AutoReset {
    /** Reset at the next step, whose action is ignored: reward 0, not terminated or truncated. */
    NEXT_STEP,
    /** Reset in the step that ended the episode; its own observation is the final one. */
    SAME_STEP,
    /** No reset: the caller resets ({@link VectorEnvironment#reset(boolean[])}). */
    DISABLED;

    /** The mode of {@link VectorEnvironment#of(int, int, java.util.function.IntFunction)}. */
    public static final AutoReset DEFAULT = SAME_STEP;
    /** Gymnasium 1.x's default. */
    public static final AutoReset GYMNASIUM_DEFAULT = NEXT_STEP;
}
