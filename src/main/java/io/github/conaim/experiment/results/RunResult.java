package io.github.conaim.experiment.results;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * Everything a finished learning run leaves behind (SPEC §6): its configuration and parameters,
 * the per-episode metrics of training and testing, the test trajectories, the attentional trace
 * of the first test run, and what it cost. {@code io.github.conaim.experiment.results.ResultsStore}
 * writes it to, and reads it from, a folder {@code <out>/<slug>/seed-<n>/}.
 *
 * @param configuration    the experiment and state mode
 * @param seed             the run's seed, non-negative
 * @param config           every parameter of the run
 * @param actionNames      the names of the experiment's actions in Q-table order ({@link #actionNames(ActionSet)})
 * @param train            one row per training episode, phase {@link EpisodeMetrics#TRAIN}
 * @param test             one row per greedy test run, phase {@link EpisodeMetrics#TEST}
 * @param testTrajectories the poses of each test run, one list per row of {@code test}
 * @param attention        the salience map and winner of every cycle of test run 0 for an attentive
 *                         agent; empty for a non-attentive one (or when not recorded)
 * @param wallSeconds      wall-clock seconds the run took (training and testing)
 * @param totalCycles      cognitive cycles run (training and testing, including those before a resume)
 * @param resumedFromEpisode the training episode the run resumed at from a checkpoint, 0 for a
 *                         straight run; {@code wallSeconds} then covers only the part after it
 */
public record RunResult(Configuration configuration, long seed, ExperimentConfig config, List<String> actionNames,
        List<EpisodeMetrics> train, List<EpisodeMetrics> test, List<List<TimedPose>> testTrajectories,
        List<AttentionSample> attention, double wallSeconds, long totalCycles, int resumedFromEpisode,
        long cyclesRun) implements ThesisMeasure.TestCounts {

    /**
     * Checks the parts agree and copies them.
     *
     * @throws IllegalArgumentException naming the part that is wrong
     */
    public RunResult {
        Objects.requireNonNull(configuration, "configuration");
        Objects.requireNonNull(config, "config");
        if (seed < 0) {
            throw new IllegalArgumentException("seed must not be negative, got " + seed);
        }
        List<String> expected = actionNames(configuration.experiment().actions());
        if (!expected.equals(actionNames)) {
            throw new IllegalArgumentException(configuration + ": action names must be " + expected
                    + " (the experiment's action set), got " + actionNames);
        }
        actionNames = List.copyOf(actionNames);
        train = checkPhase(train, EpisodeMetrics.TRAIN, actionNames.size());
        test = checkPhase(test, EpisodeMetrics.TEST, actionNames.size());
        Objects.requireNonNull(testTrajectories, "testTrajectories");
        if (testTrajectories.size() != test.size()) {
            throw new IllegalArgumentException("one trajectory per test run: " + test.size() + " test runs, "
                    + testTrajectories.size() + " trajectories");
        }
        List<List<TimedPose>> trajectories = new ArrayList<>();
        for (List<TimedPose> t : testTrajectories) {
            trajectories.add(List.copyOf(t));
        }
        testTrajectories = List.copyOf(trajectories);
        attention = List.copyOf(attention);
        if (!attention.isEmpty() && !configuration.experiment().attentive()) {
            throw new IllegalArgumentException(configuration + " is non-attentive: it has no attention trace, got "
                    + attention.size() + " samples");
        }
        if (!(wallSeconds >= 0) || !Double.isFinite(wallSeconds)) {
            throw new IllegalArgumentException("wallSeconds must be a non-negative number, got " + wallSeconds);
        }
        if (totalCycles < 0) {
            throw new IllegalArgumentException("totalCycles must not be negative, got " + totalCycles);
        }
        if (cyclesRun < 0 || cyclesRun > totalCycles) {
            throw new IllegalArgumentException("cyclesRun must be in [0, totalCycles " + totalCycles + "], got "
                    + cyclesRun);
        }
        if (resumedFromEpisode < 0 || resumedFromEpisode > train.size()) {
            throw new IllegalArgumentException("resumedFromEpisode must be in [0, " + train.size() + "], got "
                    + resumedFromEpisode);
        }
    }

    /** A run whose cycles all ran in the process that timed it. */
    public RunResult(Configuration configuration, long seed, ExperimentConfig config, List<String> actionNames,
            List<EpisodeMetrics> train, List<EpisodeMetrics> test, List<List<TimedPose>> testTrajectories,
            List<AttentionSample> attention, double wallSeconds, long totalCycles, int resumedFromEpisode) {
        this(configuration, seed, config, actionNames, train, test, testTrajectories, attention, wallSeconds,
                totalCycles, resumedFromEpisode, totalCycles);
    }

    /** A run that went straight through (not resumed from a checkpoint). */
    public RunResult(Configuration configuration, long seed, ExperimentConfig config, List<String> actionNames,
            List<EpisodeMetrics> train, List<EpisodeMetrics> test, List<List<TimedPose>> testTrajectories,
            List<AttentionSample> attention, double wallSeconds, long totalCycles) {
        this(configuration, seed, config, actionNames, train, test, testTrajectories, attention, wallSeconds,
                totalCycles, 0);
    }

    /**
     * The result of an {@link ExperimentRun}.
     *
     * @param out         what the run produced
     * @param wallSeconds wall-clock seconds {@link ExperimentRun#run()} took
     * @return the result to store
     */
    public static RunResult of(ExperimentRun.Output out, double wallSeconds) {
        return new RunResult(out.configuration(), out.seed(), out.params(), out.actionNames(), out.train(), out.test(),
                out.testTrajectories(), out.attentionTrace(), wallSeconds, out.totalCycles(), out.resumedFromEpisode(),
                out.cyclesRun());
    }

    private static List<EpisodeMetrics> checkPhase(List<EpisodeMetrics> rows, String phase, int actions) {
        Objects.requireNonNull(rows, phase);
        for (EpisodeMetrics m : rows) {
            if (!phase.equals(m.phase())) {
                throw new IllegalArgumentException("the " + phase + " rows must have phase '" + phase + "', episode "
                        + m.episode() + " has '" + m.phase() + "'");
            }
            if (m.actionCounts().length != actions) {
                throw new IllegalArgumentException(phase + " episode " + m.episode() + ": " + m.actionCounts().length
                        + " action counts, the action set has " + actions);
            }
        }
        return List.copyOf(rows);
    }

    /** @return the names of {@code actions} in Q-table order, e.g. {@code [MOVE_FORWARD, TURN_LEFT, ...]} */
    public static List<String> actionNames(ActionSet actions) {
        List<String> names = new ArrayList<>();
        for (Action a : actions.asList()) {
            names.add(a.name());
        }
        return List.copyOf(names);
    }

    /** @return e.g. {@code EXP02-salience} */
    public String slug() {
        return configuration.slug();
    }

    /** @return the means of the training episodes */
    public PhaseStats trainStats() {
        return PhaseStats.of(train, actionNames.size());
    }

    /** @return the means of the test runs */
    public PhaseStats testStats() {
        return PhaseStats.of(test, actionNames.size());
    }

    /**
     * @param action an action of the set
     * @return its mean count over the test runs (NaN without test runs)
     * @throws IllegalArgumentException if the set has no such action
     */
    @Override
    public double meanTestActionCount(Action action) {
        int i = configuration.experiment().actions().indexOf(action);
        if (i < 0) {
            throw new IllegalArgumentException(configuration + " has no action " + action);
        }
        return testStats().meanActionCount(i);
    }

    /**
     * @return cycles per wall-clock second over the cycles run in the timed process
     *         ({@link #cyclesRun}: a resumed run's cycles before its checkpoint took other time);
     *         NaN when the wall time is 0
     */
    public double cyclesPerSecond() {
        return wallSeconds > 0 ? cyclesRun / wallSeconds : Double.NaN;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof RunResult r && configuration.equals(r.configuration) && seed == r.seed
                && config.equals(r.config) && actionNames.equals(r.actionNames)
                && train.equals(r.train) && test.equals(r.test) && testTrajectories.equals(r.testTrajectories)
                && attention.equals(r.attention) && Double.compare(wallSeconds, r.wallSeconds) == 0
                && totalCycles == r.totalCycles && resumedFromEpisode == r.resumedFromEpisode
                && cyclesRun == r.cyclesRun;
    }

    @Override
    public int hashCode() {
        return Objects.hash(configuration, seed, config, actionNames, train, test, testTrajectories,
                attention, wallSeconds, totalCycles, resumedFromEpisode);
    }

    @Override
    public String toString() {
        return slug() + "/seed-" + seed + "[train=" + train.size() + ", test=" + test.size() + ", attention="
                + attention.size() + ", wall=" + wallSeconds + " s, cycles=" + totalCycles
                + (resumedFromEpisode > 0 ? ", resumed at " + resumedFromEpisode : "") + "]";
    }
}
