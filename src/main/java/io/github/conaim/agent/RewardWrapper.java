package io.github.conaim.agent;

/**
 * A wrapper that changes the rewards, Gymnasium's {@code RewardWrapper}: each step's reward is
 * {@link #reward(Environment.StepResult)} of the wrapped step. A subclass overrides it, and
 * {@link #episodeStarted()} when it keeps a state per episode. The spaces are the wrapped ones.
 */
public abstract class RewardWrapper extends EnvWrapper {

    /** @param env the environment to wrap */
    protected RewardWrapper(Env env) {
        super(env);
    }

    /**
     * @param step the wrapped environment's step
     * @return its reward as this wrapper gives it, finite
     */
    protected abstract double reward(Environment.StepResult step);

    /** Called after each reset, before its observation is returned; by default nothing. */
    protected void episodeStarted() {
    }

    @Override
    public Environment.Reset reset(long seed) {
        Environment.Reset r = env.reset(seed);
        episodeStarted();
        return r;
    }

    @Override
    public Environment.Reset reset() {
        Environment.Reset r = env.reset();
        episodeStarted();
        return r;
    }

    @Override
    public Environment.StepResult step(int action) {
        Environment.StepResult r = env.step(action);
        double reward = reward(r);
        if (!Double.isFinite(reward)) {
            throw new IllegalStateException(getClass().getSimpleName() + " gave the reward " + reward);
        }
        return new Environment.StepResult(r.observation(), reward, r.terminated(), r.truncated(), r.info());
    }
}
