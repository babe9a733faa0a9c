package io.github.conaim.learning;

/**
 * ε decaying linearly from {@code start} at the first episode to {@code end} at the last
 * (thesis §7.5: 0.95 decaying linearly to 0): for episode k of N,
 * {@code ε(k) = start·(1 − k/(N−1)) + end·k/(N−1)}; both endpoints are exact.
 */
public final class LinearEpsilonSchedule implements EpsilonSchedule {

    /** SPEC §6: ε at the first episode. */
    public static final double DEFAULT_START = 0.95;
    /** SPEC §6: ε at the last episode. */
    public static final double DEFAULT_END = 0.0;

    private final double start;
    private final double end;
    private final int episodes;

    /**
     * @param start    ε at episode 0, in [0, 1]
     * @param end      ε at episode {@code episodes − 1}, in [0, 1]
     * @param episodes number of episodes, positive; with 1, ε = start
     */
    public LinearEpsilonSchedule(double start, double end, int episodes) {
        if (!(start >= 0.0 && start <= 1.0)) {
            throw new IllegalArgumentException("start epsilon must be in [0, 1], got " + start);
        }
        if (!(end >= 0.0 && end <= 1.0)) {
            throw new IllegalArgumentException("end epsilon must be in [0, 1], got " + end);
        }
        if (episodes <= 0) {
            throw new IllegalArgumentException("episodes must be positive, got " + episodes);
        }
        this.start = start;
        this.end = end;
        this.episodes = episodes;
    }

    /** @return the thesis schedule, 0.95 → 0 over {@code episodes} episodes */
    public static LinearEpsilonSchedule thesis(int episodes) {
        return new LinearEpsilonSchedule(DEFAULT_START, DEFAULT_END, episodes);
    }

    /**
     * @throws IllegalArgumentException if {@code episode} is outside [0, episodes)
     */
    @Override
    public double epsilon(int episode) {
        if (episode < 0 || episode >= episodes) {
            throw new IllegalArgumentException("episode " + episode + " outside [0, " + episodes + ")");
        }
        if (episodes == 1) {
            return start;
        }
        double f = (double) episode / (episodes - 1);
        return start * (1.0 - f) + end * f;
    }

    /** @return the number of episodes */
    public int getEpisodes() {
        return episodes;
    }

    @Override
    public String toString() {
        return "LinearEpsilonSchedule[" + start + " -> " + end + " over " + episodes + " episodes]";
    }
}
