package io.github.conaim.app.cli;

import io.github.conaim.experiment.EpisodeMetrics;
import io.github.conaim.experiment.Job;
import io.github.conaim.experiment.Reproduction;
import java.io.PrintStream;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * A progress bar on stderr over every episode and test run of a set of jobs, with the mean reward
 * of the last window of training episodes and the ETA.
 */
final class ProgressReporter implements Reproduction.Listener, AutoCloseable {

    private final ProgressBar bar;
    private final int perJob;
    private final Map<Job, Double> recent = new ConcurrentHashMap<>();

    ProgressReporter(String task, List<Job> jobs, int episodes, int testRuns, boolean enabled, PrintStream err) {
        this.perJob = episodes + testRuns;
        long total = (long) jobs.size() * perJob;
        this.bar = enabled
                ? new ProgressBarBuilder().setTaskName(task).setInitialMax(total).setStyle(ProgressBarStyle.ASCII)
                        .setUpdateIntervalMillis(500).setConsumer(new ConsoleProgressBarConsumer(err))
                        .showSpeed().build()
                : null;
    }

    @Override
    public void progress(Job job, String phase, int done, int total, double recentMeanReward) {
        if (bar == null) {
            return;
        }
        if (EpisodeMetrics.TRAIN.equals(phase)) {
            recent.put(job, recentMeanReward);
        }
        bar.step();
        double mean = recent.values().stream().mapToDouble(Double::doubleValue).average().orElse(0);
        bar.setExtraMessage(String.format(" reward(last window) %.1f", mean));
    }

    @Override
    public void skipped(Job job) {
        if (bar != null) {
            bar.stepBy(perJob);
        }
    }

    @Override
    public void close() {
        if (bar != null) {
            bar.close();
        }
    }
}
