package io.github.conaim.experiment.run;

/** Told as a run advances; the CLI draws a progress bar from it. */
@FunctionalInterface
public interface RunProgress {

    /** Ignores everything. */
    RunProgress NONE = (phase, done, total, recentMeanReward) -> { };

    /**
     * @param phase            {@link EpisodeMetrics#TRAIN} or {@link EpisodeMetrics#TEST}
     * @param done             episodes (or test runs) finished in that phase
     * @param total            episodes (or test runs) in that phase
     * @param recentMeanReward mean total reward of the last window of episodes
     */
    void episodeDone(String phase, int done, int total, double recentMeanReward);
}
