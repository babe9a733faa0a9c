package io.github.conaim.experiment.study;

import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import java.util.List;
import java.util.Objects;

/**
 * The task score: how well an agent explores without crashing, on one seed, between two references
 * on the same body, start poses and test length.
 *
 * <p>A test run's <b>area</b> is the number of distinct 0.25 m cells its centre visited up to its
 * first collision (a collision ends a test run, and what was covered is kept). Per seed, each of
 * the three is averaged over the seed's test runs first: the agent's area A, its untrained twin's
 * A₀ and the {@link io.github.conaim.behavior.ReflexExplorer}'s A₁. The score is
 * <pre>  S = (A − A₀) / (A₁ − A₀)</pre>
 * 0 for the twin, 1 for the reflex explorer; it is not clamped, so an agent below its twin scores
 * below 0 and one above the reflex above 1. When A₁ ≤ A₀ the references do not separate and the
 * score is NaN (undefined).
 *
 * <p>Beside it, per seed: the <b>pooled forward share</b> (forward actions, those whose
 * {@link Action.Motion} is FORWARD, over all the seed's test actions: runs weigh by their length),
 * the mean distance travelled per test run, and the collision rate (collided test runs over test
 * runs). Standing still, spinning and shimmying survive but cover few cells, so they score near 0;
 * crashing early covers few cells too.
 *
 * @param seed          the seed
 * @param score         S, NaN when the references do not separate
 * @param area          A, mean cells per test run
 * @param twinArea      A₀
 * @param reflexArea    A₁
 * @param forwardShare  pooled forward share, 0 when no action was taken
 * @param distance      mean distance per test run, m
 * @param collisionRate collided test runs over test runs
 * @param runs          test runs
 */
public record TaskScore(long seed, double score, double area, double twinArea, double reflexArea, double forwardShare,
        double distance, double collisionRate, int runs) {

    /** A seed counts as doing the task at this score or above. */
    public static final double GOOD = 0.5;
    /** A seed counts as at least partly doing the task at this score or above. */
    public static final double PARTLY = 0.3;

    /**
     * @param seed    the seed
     * @param agent   the agent's test runs on the seed
     * @param actions the agent's action set, in the order of its action counts
     * @param twin    its untrained twin's test runs
     * @param reflex  the reflex explorer's test runs
     * @return the seed's score
     * @throws IllegalArgumentException when a list is empty
     */
    public static TaskScore of(long seed, List<EpisodeMetrics> agent, ActionSet actions, List<EpisodeMetrics> twin,
            List<EpisodeMetrics> reflex) {
        Objects.requireNonNull(actions, "actions");
        double a = meanArea(agent, "agent");
        double a0 = meanArea(twin, "twin");
        double a1 = meanArea(reflex, "reflex");
        long forward = 0;
        long all = 0;
        double distance = 0;
        int collided = 0;
        for (EpisodeMetrics m : agent) {
            int[] c = m.actionCounts();
            if (c.length != actions.size()) {
                throw new IllegalArgumentException("a test run has " + c.length + " action counts, the action set "
                        + actions.size());
            }
            for (int i = 0; i < c.length; i++) {
                all += c[i];
                if (actions.get(i).motion() == Action.Motion.FORWARD) {
                    forward += c[i];
                }
            }
            distance += m.distance();
            collided += m.collided() ? 1 : 0;
        }
        return new TaskScore(seed, score(a, a0, a1), a, a0, a1, all == 0 ? 0 : (double) forward / all,
                distance / agent.size(), (double) collided / agent.size(), agent.size());
    }

    /** @return (a − a0) / (a1 − a0), NaN unless a1 &gt; a0 */
    public static double score(double a, double a0, double a1) {
        return a1 > a0 ? (a - a0) / (a1 - a0) : Double.NaN;
    }

    private static double meanArea(List<EpisodeMetrics> runs, String whose) {
        if (runs == null || runs.isEmpty()) {
            throw new IllegalArgumentException("the " + whose + " has no test runs");
        }
        double s = 0;
        for (EpisodeMetrics m : runs) {
            s += m.areaCells();
        }
        return s / runs.size();
    }

    /**
     * The scores of one agent over seeds.
     *
     * @param seeds one score per seed, in seed order
     */
    public record Summary(List<TaskScore> seeds) {

        /** Bootstrap rounds of the median's interval. */
        public static final int ROUNDS = 2000;

        /** @throws IllegalArgumentException for no seeds */
        public Summary {
            seeds = List.copyOf(seeds);
            if (seeds.isEmpty()) {
                throw new IllegalArgumentException("a task summary needs at least one seed");
            }
        }

        /** @return the defined scores (NaN ones left out) */
        public double[] scores() {
            return seeds.stream().mapToDouble(TaskScore::score).filter(v -> !Double.isNaN(v)).toArray();
        }

        /** @return the median score over seeds, NaN when none is defined */
        public double median() {
            return Statistics.median(scores());
        }

        /** @return the 25% quantile of the scores */
        public double q25() {
            double[] s = scores();
            return s.length == 0 ? Double.NaN : Statistics.quantile(s, 0.25);
        }

        /** @return the 75% quantile of the scores */
        public double q75() {
            double[] s = scores();
            return s.length == 0 ? Double.NaN : Statistics.quantile(s, 0.75);
        }

        /** @return the median with a 95% bootstrap interval over seeds (seed 0 of the resampling) */
        public Statistics.Estimate medianCi() {
            return Statistics.medianCi(scores(), ROUNDS, 0L);
        }

        /** @return the share of seeds whose score is at least {@code bar} (an undefined score is not) */
        public double shareAtLeast(double bar) {
            return (double) seeds.stream().filter(s -> s.score() >= bar).count() / seeds.size();
        }

        /** @return the mean over seeds of the seeds' pooled forward shares */
        public double forwardShare() {
            return seeds.stream().mapToDouble(TaskScore::forwardShare).average().orElse(Double.NaN);
        }

        /** @return the mean over seeds of the seeds' collision rates */
        public double collisionRate() {
            return seeds.stream().mapToDouble(TaskScore::collisionRate).average().orElse(Double.NaN);
        }

        /** @return the mean over seeds of the mean distance per test run, m */
        public double distance() {
            return seeds.stream().mapToDouble(TaskScore::distance).average().orElse(Double.NaN);
        }

        /** @return the one-sided Wilcoxon signed-rank p of the agent's area above its twin's, seeds paired */
        public double pAboveTwin() {
            return Statistics.wilcoxonSignedRankGreater(seeds.stream().mapToDouble(TaskScore::area).toArray(),
                    seeds.stream().mapToDouble(TaskScore::twinArea).toArray());
        }
    }
}
