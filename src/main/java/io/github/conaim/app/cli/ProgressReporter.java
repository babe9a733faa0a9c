package io.github.conaim.app.cli;

import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.study.Job;
import io.github.conaim.experiment.study.Reproduction;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.function.LongSupplier;

/**
 * Progress on stderr over the training episodes and the test runs of a set of jobs, counted apart,
 * with the mean reward of the last window of training episodes and an ETA. The ETA comes from the
 * throughput measured after a warm-up ({@link #WARM_UP_NANOS}: the JVM compiling, the first
 * episodes' caches), over at least {@link #MEASURE_NANOS}, and is not shown before; skipped
 * (already complete) work counts as done but not as throughput. On a terminal it is one line of at
 * most {@link #WIDTH} columns redrawn in place; when stderr is not a terminal (a log file, a pipe,
 * a batch scheduler) it is one plain line every few seconds,
 * {@code TASK: E/E training episodes, T/T test runs (P%), reward(last window) R, ETA T}, and a last
 * line when it closes.
 */
final class ProgressReporter implements Reproduction.Listener, AutoCloseable {

    /** How progress is shown. */
    enum Style {
        /** The line redrawn in place. */
        BAR,
        /** Plain lines every {@link #PLAIN_INTERVAL_NANOS}. */
        PLAIN,
        /** Nothing. */
        NONE
    }

    /** Time between two plain progress lines. */
    static final long PLAIN_INTERVAL_NANOS = TimeUnit.SECONDS.toNanos(5);
    /** Time between two redraws of the bar. */
    static final long BAR_INTERVAL_NANOS = TimeUnit.MILLISECONDS.toNanos(250);
    /** No throughput is measured before this much time has passed. */
    static final long WARM_UP_NANOS = TimeUnit.SECONDS.toNanos(10);
    /** The throughput behind an ETA is measured over at least this long after the warm-up. */
    static final long MEASURE_NANOS = TimeUnit.SECONDS.toNanos(5);
    /** The bar's line fits an 80-column terminal. */
    static final int WIDTH = 79;

    private final String task;
    private final Style style;
    private final PrintStream err;
    private final LongSupplier nanos;
    private final int episodes;
    private final int testRuns;
    private final long totalTrain;
    private final long totalTest;
    private final long start;
    private final Map<Job, Double> recent = new ConcurrentHashMap<>();
    private long doneTrain;
    private long doneTest;
    private long skipped;
    private long lastLine;
    private long warmedAt = -1;
    private long workedAtWarm;
    private boolean printed;
    private int barLength;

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
        this.episodes = episodes;
        this.testRuns = testRuns;
        this.totalTrain = (long) jobs.size() * episodes;
        this.totalTest = (long) jobs.size() * testRuns;
        this.start = nanos.getAsLong();
        this.lastLine = start;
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
        boolean train = EpisodeMetrics.TRAIN.equals(phase);
        if (train) {
            recent.put(job, recentMeanReward);
        }
        step(train ? 1 : 0, train ? 0 : 1, false);
    }

    @Override
    public void skipped(Job job) {
        if (style != Style.NONE) {
            step(episodes, testRuns, true);
        }
    }

    private synchronized void step(long train, long test, boolean skip) {
        doneTrain += train;
        doneTest += test;
        if (skip) {
            skipped += train + test;
        }
        long now = nanos.getAsLong();
        if (warmedAt < 0 && now - start >= WARM_UP_NANOS) {
            warmedAt = now;
            workedAtWarm = worked();
        }
        long interval = style == Style.BAR ? BAR_INTERVAL_NANOS : PLAIN_INTERVAL_NANOS;
        if (now - lastLine >= interval) {
            lastLine = now;
            if (style == Style.BAR) {
                draw(barLine(now));
            } else {
                line(now);
            }
        }
    }

    private long worked() {
        return doneTrain + doneTest - skipped;
    }

    private long done() {
        return doneTrain + doneTest;
    }

    private long total() {
        return totalTrain + totalTest;
    }

    /** @return the seconds left from the throughput measured since the warm-up, or NaN before it is known */
    double etaSeconds(long now) {
        if (warmedAt < 0 || now - warmedAt < MEASURE_NANOS) {
            return Double.NaN;
        }
        long since = worked() - workedAtWarm;
        if (since <= 0) {
            return Double.NaN;
        }
        double rate = since / ((now - warmedAt) / 1e9);
        return (total() - done()) / rate;
    }

    private String eta(long now) {
        double s = etaSeconds(now);
        return Double.isNaN(s) ? "ETA after warm-up" : "ETA " + duration(s);
    }

    private double meanRecent() {
        return recent.values().stream().mapToDouble(Double::doubleValue).average().orElse(0);
    }

    private double percent() {
        return total() == 0 ? 100.0 : 100.0 * done() / total();
    }

    private void line(long now) {
        err.println(String.format(Locale.ROOT, "%s: %d/%d training episodes, %d/%d test runs (%.0f%%), reward(last"
                + " window) %.1f, %s", task, doneTrain, totalTrain, doneTest, totalTest, percent(), meanRecent(),
                eta(now)));
        err.flush();
        printed = true;
    }

    /**
     * {@code TASK  42% [#####.......] ep 420/1000 test 0/9 R 12.3 ETA 3m 05s}, at most {@link #WIDTH}
     * columns: the bar takes what the rest leaves, the task is cut short when even a short bar
     * would not fit.
     */
    String barLine(long now) {
        String eta = eta(now).replace("ETA after warm-up", "ETA -");
        String rest = String.format(Locale.ROOT, " ep %d/%d test %d/%d R %.1f %s", doneTrain, totalTrain, doneTest,
                totalTest, meanRecent(), eta);
        String pct = String.format(Locale.ROOT, " %3.0f%% ", percent());
        String name = task;
        int room = WIDTH - name.length() - pct.length() - rest.length() - 2;
        if (room < 10) {
            int keep = Math.max(4, name.length() - (10 - room));
            name = name.length() > keep ? name.substring(0, keep - 1) + "~" : name;
            room = WIDTH - name.length() - pct.length() - rest.length() - 2;
        }
        int width = Math.max(0, room);
        int filled = (int) Math.round(width * percent() / 100.0);
        String bar = "#".repeat(Math.min(width, filled)) + ".".repeat(Math.max(0, width - filled));
        String out = name + pct + "[" + bar + "]" + rest;
        return out.length() > WIDTH ? out.substring(0, WIDTH) : out;
    }

    private void draw(String text) {
        StringBuilder sb = new StringBuilder("\r").append(text);
        if (text.length() < barLength) {
            sb.append(" ".repeat(barLength - text.length()));
        }
        barLength = text.length();
        err.print(sb);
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
        if (style == Style.NONE || (!printed && done() == 0)) {
            return;
        }
        long now = nanos.getAsLong();
        double elapsed = (now - start) / 1e9;
        String end = String.format(Locale.ROOT, "%s: %d/%d training episodes, %d/%d test runs in %s, reward(last window)"
                + " %.1f", task, doneTrain, totalTrain, doneTest, totalTest, duration(elapsed), meanRecent());
        if (style == Style.BAR) {
            // clear the redrawn line, then the summary as an ordinary line (it may be longer)
            err.print("\r" + " ".repeat(barLength) + "\r");
            err.println(end);
            err.flush();
        } else {
            err.println(end);
            err.flush();
        }
    }
}
