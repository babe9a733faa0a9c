package io.github.conaim.agent;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

/**
 * Gymnasium's {@code RecordEpisodeStatistics}: the step that ends an episode (terminated or
 * truncated) carries, in its information under {@value #KEY}, the episode's return (the sum of
 * its rewards, as this wrapper sees them), length (its steps) and duration; the last
 * {@code bufferLength} of each are kept ({@link #returns()}, {@link #lengths()}). The duration is
 * simulated seconds (the body's clock), not wall-clock time, so that it is deterministic.
 */
public final class RecordEpisodeStatistics extends EnvWrapper {

    /** The information key of an ended episode's statistics. */
    public static final String KEY = "episode";

    /**
     * One ended episode.
     *
     * @param r the return: the sum of its rewards
     * @param l the length: its steps
     * @param t its duration, simulated seconds
     */
    public record Statistics(double r, int l, double t) {
    }

    private final int bufferLength;
    private final Deque<Double> returns = new ArrayDeque<>();
    private final Deque<Integer> lengths = new ArrayDeque<>();
    private double episodeReturn;
    private int episodeLength;
    private long startMs;

    /** Keeps the last 100 episodes. */
    public RecordEpisodeStatistics(Env env) {
        this(env, 100);
    }

    /**
     * @param env          the environment to wrap
     * @param bufferLength how many ended episodes to keep, positive
     */
    public RecordEpisodeStatistics(Env env, int bufferLength) {
        super(env);
        if (bufferLength < 1) {
            throw new IllegalArgumentException("bufferLength must be positive, got " + bufferLength);
        }
        this.bufferLength = bufferLength;
    }

    @Override
    public Environment.Reset reset(long seed) {
        return started(env.reset(seed));
    }

    @Override
    public Environment.Reset reset() {
        return started(env.reset());
    }

    private Environment.Reset started(Environment.Reset r) {
        episodeReturn = 0;
        episodeLength = 0;
        startMs = r.info().timeMs();
        return r;
    }

    @Override
    public Environment.StepResult step(int action) {
        Environment.StepResult r = env.step(action);
        episodeReturn += r.reward();
        episodeLength++;
        if (!r.done()) {
            return r;
        }
        Statistics s = new Statistics(episodeReturn, episodeLength, (r.info().timeMs() - startMs) / 1000.0);
        push(returns, s.r());
        push(lengths, s.l());
        return new Environment.StepResult(r.observation(), r.reward(), r.terminated(), r.truncated(),
                r.info().with(KEY, s));
    }

    private <T> void push(Deque<T> q, T v) {
        q.addLast(v);
        if (q.size() > bufferLength) {
            q.removeFirst();
        }
    }

    /** @return the last ended episodes' returns, oldest first */
    public List<Double> returns() {
        return new ArrayList<>(returns);
    }

    /** @return the last ended episodes' lengths, oldest first */
    public List<Integer> lengths() {
        return new ArrayList<>(lengths);
    }
}
