package io.github.conaim.agent;

/**
 * Gymnasium's {@code TimeLimit}: the step that reaches {@code maxEpisodeSteps} steps since the
 * last reset is truncated (unless it terminated). The wrapped environment's own action limit
 * still applies; {@link #envSpec()} reports the smaller of the two. After a truncation the caller
 * resets, as after any end.
 */
public final class TimeLimit extends EnvWrapper {

    private final int maxEpisodeSteps;
    private int steps;

    /**
     * @param env             the environment to wrap
     * @param maxEpisodeSteps the limit, positive
     */
    public TimeLimit(Env env, int maxEpisodeSteps) {
        super(env);
        if (maxEpisodeSteps < 1) {
            throw new IllegalArgumentException("maxEpisodeSteps must be positive, got " + maxEpisodeSteps);
        }
        this.maxEpisodeSteps = maxEpisodeSteps;
    }

    @Override
    public Environment.Reset reset(long seed) {
        steps = 0;
        return env.reset(seed);
    }

    @Override
    public Environment.Reset reset() {
        steps = 0;
        return env.reset();
    }

    @Override
    public Environment.StepResult step(int action) {
        Environment.StepResult r = env.step(action);
        steps++;
        if (steps >= maxEpisodeSteps && !r.terminated() && !r.truncated()) {
            return new Environment.StepResult(r.observation(), r.reward(), false, true, r.info());
        }
        return r;
    }

    /** @return the wrapped spec with the smaller of the two limits */
    @Override
    public EnvSpec envSpec() {
        EnvSpec s = env.envSpec();
        return new EnvSpec(s.id(), s.profile(), Math.min(s.maxEpisodeSteps(), maxEpisodeSteps), s.metadata());
    }

    /** @return the steps since the last reset */
    public int elapsedSteps() {
        return steps;
    }
}
