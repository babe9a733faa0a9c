package io.github.conaim.app.cli;

import io.github.conaim.experiment.EpisodeMetrics;
import io.github.conaim.experiment.Job;
import io.github.conaim.experiment.Reproduction;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.function.LongSupplier;
import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * Progress on stderr over every episode and test run of a set of jobs, with the mean reward of
 * the last window of training episodes and the ETA. On a terminal it is a progress bar; when
 * stderr is not a terminal (a log file, a pipe, a batch scheduler) it is one plain line every few
 * seconds, {@code TASK: DONE/TOTAL episodes (P%), reward(last window) R, ETA T}, and a last line
 * when it closes.
 */
final class ProgressReporter implements Reproduction.Listener, AutoCloseable {

    /** How progress is shown. */
    enum Style {
        /** The interactive progress bar. */
        BAR,
        /** Plain lines every {@link #PLAIN_INTERVAL_NANOS}. */
        PLAIN,
        /** Nothing. */
        NONE
    }

    /** Time between two plain progress lines. */
    static final long PLAIN_INTERVAL_NANOS = TimeUnit.SECONDS.toNanos(5);

    private final String task;
    private final Style style;
    private final ProgressBar bar;
    private final PrintStream err;
    private final LongSupplier nanos;
    private final int perJob;
    private final long total;
    private final long start;
    private final Map<Job, Double> recent = new ConcurrentHashMap<>();
    private long done;
    private long skippedSteps;
    private long lastLine;
    private boolean printed;

    /** A bar when stderr is a terminal, plain lines otherwise, nothing unless {@code enabled}. */
    ProgressReporter(String task, List<Job> jobs, int episodes, int testRuns, boolean enabled, PrintStream err) {
        this(task, jobs, episodes, testRuns, !enabled ? Style.NONE : stderrIsTerminal() ? Style.BAR : Style.PLAIN,
                err, System::nanoTime);
    }

    ProgressReporter(String task, List<Job> jobs, int episodes, int testRuns, Style style, PrintStream err,
            LongSupplier nanos) {
        this.task = task;
        this.style = style;
        this.err = err;
        this.nanos = nanos;
        this.perJob = episodes + testRuns;
        this.total = (long) jobs.size() * perJob;
        this.start = nanos.getAsLong();
        this.lastLine = start;
        this.bar = style == Style.BAR
                ? new ProgressBarBuilder().setTaskName(task).setInitialMax(total).setStyle(ProgressBarStyle.ASCII)
                        .setUpdateIntervalMillis(500).setConsumer(new ConsoleProgressBarConsumer(err))
                        .showSpeed().build()
                : null;
    }

    /**
     * @return whether this process's stderr is a terminal: on Linux from what file descriptor 2
     *         points at, elsewhere whether the JVM has a console; never with {@code TERM=dumb}
     */
    static boolean stderrIsTerminal() {
        if ("dumb".equals(System.getenv("TERM"))) {
            return false;
        }
        Path fd2 = Path.of("/proc/self/fd/2");
        try {
            if (Files.isSymbolicLink(fd2)) {
                String target = Files.readSymbolicLink(fd2).toString();
                return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty");
            }
        } catch (java.io.IOException | SecurityException e) {
            // fall through to the portable test
        }
        return System.console() != null;
    }

    @Override
    public void progress(Job job, String phase, int jobDone, int jobTotal, double recentMeanReward) {
        if (style == Style.NONE) {
            return;
        }
        if (EpisodeMetrics.TRAIN.equals(phase)) {
            recent.put(job, recentMeanReward);
        }
        if (bar != null) {
            bar.step();
            bar.setExtraMessage(String.format(Locale.ROOT, " reward(last window) %.1f", meanRecent()));
            return;
        }
        step(1, false);
    }

    @Override
    public void skipped(Job job) {
        if (bar != null) {
            bar.stepBy(perJob);
        } else if (style == Style.PLAIN) {
            step(perJob, true);
        }
    }

    private synchronized void step(long n, boolean skipped) {
        done += n;
        if (skipped) {
            skippedSteps += n;
        }
        long now = nanos.getAsLong();
        if (now - lastLine >= PLAIN_INTERVAL_NANOS) {
            lastLine = now;
            line(now);
        }
    }

    private double meanRecent() {
        return recent.values().stream().mapToDouble(Double::doubleValue).average().orElse(0);
    }

    private void line(long now) {
        double elapsed = (now - start) / 1e9;
        long worked = done - skippedSteps;
        String eta = worked <= 0 ? "?" : duration(elapsed * (total - done) / worked);
        err.println(String.format(Locale.ROOT, "%s: %d/%d episodes (%.0f%%), reward(last window) %.1f, ETA %s",
                task, done, total, total == 0 ? 100.0 : 100.0 * done / total, meanRecent(), eta));
        err.flush();
        printed = true;
    }

    /** @return {@code 1h 02m}, {@code 3m 05s} or {@code 42s} */
    static String duration(double seconds) {
        long s = Math.round(Math.max(0, seconds));
        if (s >= 3600) {
            return String.format(Locale.ROOT, "%dh %02dm", s / 3600, (s % 3600) / 60);
        }
        if (s >= 60) {
            return String.format(Locale.ROOT, "%dm %02ds", s / 60, s % 60);
        }
        return s + "s";
    }

    @Override
    public synchronized void close() {
        if (bar != null) {
            bar.close();
        } else if (style == Style.PLAIN && (printed || done > 0)) {
            double elapsed = (nanos.getAsLong() - start) / 1e9;
            err.println(String.format(Locale.ROOT, "%s: %d/%d episodes in %s, reward(last window) %.1f",
                    task, done, total, duration(elapsed), meanRecent()));
            err.flush();
        }
    }
}
