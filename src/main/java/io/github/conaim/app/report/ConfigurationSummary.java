package io.github.conaim.app.report;

import io.github.conaim.app.report.AcrossSeeds.Estimate;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredRun;
import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.stats.WindowStatistics;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.ToDoubleFunction;

/**
 * The seeds of one configuration, aggregated: every per-seed number (a test-phase mean, a training
 * window's mean reward) as mean ± sample std across seeds ({@link AcrossSeeds#estimate}).
 *
 * @param configuration the configuration
 * @param runs          its complete runs, by seed
 */
public record ConfigurationSummary(Configuration configuration, List<StoredRun> runs) {

    /** Copies the runs and checks they are all of {@code configuration}. */
    public ConfigurationSummary {
        runs = List.copyOf(runs);
        if (runs.isEmpty()) {
            throw new IllegalArgumentException(configuration + ": a summary needs at least one run");
        }
        for (StoredRun r : runs) {
            if (!r.result().configuration().equals(configuration)) {
                throw new IllegalArgumentException("a run of " + r.result().configuration() + " among " + configuration);
            }
        }
    }

    /** @return the results, by seed */
    public List<RunResult> results() {
        return runs.stream().map(StoredRun::result).toList();
    }

    /** @return the seeds */
    public List<Long> seeds() {
        return runs.stream().map(r -> r.result().seed()).toList();
    }

    /** @return the first (lowest) seed's run, whose trajectories and attention trace are plotted */
    public RunResult first() {
        return runs.get(0).result();
    }

    private Estimate across(ToDoubleFunction<RunResult> perSeed) {
        return AcrossSeeds.estimate(results().stream().mapToDouble(perSeed).toArray());
    }

    /** @return the thesis table's measure (rotate action, or the non-attentive turns) across seeds, if it has one */
    public Optional<Estimate> measure() {
        return ThesisMeasure.of(configuration).map(m -> across(m::measured));
    }

    /** @return the test-phase mean count of action {@code index} across seeds */
    public Estimate testActionCount(int index) {
        return across(r -> r.testStats().meanActionCount(index));
    }

    /** @return the test-phase mean reward across seeds */
    public Estimate testReward() {
        return across(r -> r.testStats().meanReward());
    }

    /** @return the test-phase mean steps across seeds */
    public Estimate testSteps() {
        return across(r -> r.testStats().meanSteps());
    }

    /** @return the test-phase collision rate across seeds */
    public Estimate testCollisionRate() {
        return across(r -> r.testStats().collisionRate());
    }

    /** @return the training mean reward across seeds */
    public Estimate trainReward() {
        return across(r -> r.trainStats().meanReward());
    }

    /** @return the training collision rate across seeds */
    public Estimate trainCollisionRate() {
        return across(r -> r.trainStats().collisionRate());
    }

    /** @return the share of test-run-0 cycles without a winner across seeds (attentive runs with a trace) */
    public Estimate noWinnerShare() {
        return across(r -> {
            if (r.attention().isEmpty()) {
                return Double.NaN;
            }
            long none = r.attention().stream().filter(s -> !s.hasWinner()).count();
            return (double) none / r.attention().size();
        });
    }

    /** @return the fewest training episodes among the seeds */
    public int episodes() {
        return results().stream().mapToInt(r -> r.train().size()).min().orElse(0);
    }

    /** @return the window of the curves: the configured window unless too few windows result */
    public int window() {
        return AcrossSeeds.effectiveWindow(first().config().protocol().windowSize(), episodes());
    }

    /** @return the mean training reward of the first window, across seeds */
    public Estimate firstWindowReward() {
        return windowReward(0);
    }

    /** @return the mean training reward of the last full window every seed has, across seeds */
    public Estimate lastWindowReward() {
        return windowReward(lastWindowFirst());
    }

    private Estimate windowReward(int first) {
        int w = window();
        return across(r -> {
            double[] rewards = r.train().stream().mapToDouble(m -> m.totalReward()).toArray();
            WindowStatistics.Window win = WindowStatistics.window(rewards, Math.min(first, rewards.length),
                    Math.min(first + w, rewards.length));
            return win.mean();
        });
    }

    /** @return the first episode of the window {@link #lastWindowReward()} covers */
    public int lastWindowFirst() {
        int w = window();
        return episodes() < w ? 0 : (episodes() / w - 1) * w;
    }

    /** @return total wall seconds of the seeds */
    public double wallSeconds() {
        return results().stream().mapToDouble(RunResult::wallSeconds).sum();
    }

    /** @return total cycles of the seeds */
    public long totalCycles() {
        return results().stream().mapToLong(RunResult::totalCycles).sum();
    }

    /** @return each action's test-phase mean count across seeds, in action-set order */
    public List<Estimate> testActionCounts() {
        List<Estimate> out = new ArrayList<>();
        for (int a = 0; a < first().actionNames().size(); a++) {
            out.add(testActionCount(a));
        }
        return out;
    }

    /** @return whether the first run has an attention trace to plot */
    public boolean hasAttention() {
        List<AttentionSample> a = first().attention();
        return !a.isEmpty();
    }
}
