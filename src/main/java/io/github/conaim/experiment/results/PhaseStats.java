package io.github.conaim.experiment.results;

import io.github.conaim.experiment.run.EpisodeMetrics;
import java.util.List;

/**
 * Means over the episodes of one phase of a run (training or testing).
 *
 * @param episodes         episodes in the phase
 * @param meanReward       mean total reward per episode (NaN without episodes)
 * @param meanSteps        mean actions per episode (NaN without episodes)
 * @param collisions       episodes that ended in a collision
 * @param meanActionCounts mean count of each action per episode, in action-set order (NaN without episodes)
 */
public record PhaseStats(int episodes, double meanReward, double meanSteps, int collisions,
        double[] meanActionCounts) {

    /** Copies the counts, so the record stays a value. */
    public PhaseStats {
        meanActionCounts = meanActionCounts.clone();
    }

    @Override
    public double[] meanActionCounts() {
        return meanActionCounts.clone();
    }

    /** @return the mean count of action {@code index} per episode */
    public double meanActionCount(int index) {
        return meanActionCounts[index];
    }

    /** @return collisions / episodes (NaN without episodes) */
    public double collisionRate() {
        return episodes == 0 ? Double.NaN : (double) collisions / episodes;
    }

    /**
     * @param rows    the phase's episodes
     * @param actions how many actions the set has
     * @return their means
     */
    public static PhaseStats of(List<EpisodeMetrics> rows, int actions) {
        int n = rows.size();
        double reward = 0;
        double steps = 0;
        int collisions = 0;
        double[] counts = new double[actions];
        for (EpisodeMetrics m : rows) {
            reward += m.totalReward();
            steps += m.steps();
            collisions += m.collided() ? 1 : 0;
            for (int a = 0; a < actions; a++) {
                counts[a] += m.actionCount(a);
            }
        }
        for (int a = 0; a < actions; a++) {
            counts[a] = n == 0 ? Double.NaN : counts[a] / n;
        }
        return new PhaseStats(n, n == 0 ? Double.NaN : reward / n, n == 0 ? Double.NaN : steps / n, collisions,
                counts);
    }
}
