package io.github.conaim.app.report;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.ResultsFormatException;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * Builds the reproduction report from stored runs: {@code docs/reproduction.md} (any path) and its
 * plots in a folder named after it, beside it ({@code docs/reproduction/}), linked relatively so the
 * links work wherever the pair is viewed.
 *
 * <p>The report groups the runs by configuration and aggregates across seeds: the test action counts
 * beside the thesis's table of SPEC §7 ({@link ThesisMeasure} says what is counted), every action's
 * test counts, the training curves, the trajectories and attention of the lowest seed, the
 * statements of what agrees with the thesis (all computed), the parameters, seeds, wall times and
 * cycles per second, and the incomplete runs. Plots are written first, each as PNG and SVG, the
 * markdown last, each file atomically; plots of an earlier report that this one no longer draws are
 * removed.
 */
public final class ReproductionReport {

    /**
     * What was written.
     *
     * @param markdown       the report
     * @param plotDir        the folder of its plots
     * @param plots          the plots written
     * @param failedPlots    plot name → why it could not be drawn (the report says so too)
     * @param runs           complete runs reported
     * @param configurations configurations with at least one complete run
     * @param incomplete     incomplete run folders listed as missing
     */
    public record Written(Path markdown, Path plotDir, List<Path> plots, Map<String, String> failedPlots, int runs,
            int configurations, int incomplete) {
    }

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(ReproductionReport.class);
    private static final Pattern OUR_PLOT = Pattern.compile("EXP\\d\\d-.*\\.(png|svg)");

    private ReproductionReport() {
    }

    /** @return the folder of the plots of {@code markdown}: its name without {@code .md}, beside it */
    public static Path plotDir(Path markdown) {
        String name = markdown.getFileName().toString();
        String stem = name.endsWith(".md") ? name.substring(0, name.length() - 3) : name + "-plots";
        return markdown.resolveSibling(stem);
    }

    static String rewardPlot(Configuration c) {
        return c.slug() + "-reward.png";
    }

    static String actionsPlot(Configuration c) {
        return c.slug() + "-actions.png";
    }

    static String trajectoryPlot(Configuration c) {
        return c.slug() + "-trajectories.png";
    }

    static String attentionPlot(Configuration c) {
        return c.slug() + "-attention.png";
    }

    static String comparisonPlot(Experiment e) {
        return e + "-reward-modes.png";
    }

    /**
     * Reads every run under {@code sources} and writes the report.
     *
     * @param sources  result folders (merged)
     * @param markdown the report's path
     * @param renderer draws the test trajectories
     * @return what was written
     * @throws ResultsFormatException   naming the file of a complete run that cannot be read
     * @throws IllegalArgumentException if a source is not a folder
     */
    public static Written write(List<Path> sources, Path markdown, TrajectoryRenderer renderer) {
        Plotting.require();
        ResultsScan scan = ResultsStore.scan(sources);
        return write(scan, sources.stream().map(Path::toString).toList(), markdown, renderer);
    }

    /**
     * Writes the report of runs already scanned.
     *
     * @param scan        the runs
     * @param sourceNames how to name the result folders in the report
     * @param markdown    the report's path
     * @param renderer    draws the test trajectories
     * @return what was written
     */
    public static Written write(ResultsScan scan, List<String> sourceNames, Path markdown,
            TrajectoryRenderer renderer) {
        Plotting.require();
        return write(scan, sourceNames, markdown, renderer, ReportMarkdown.Header.DEFAULT, ReportProgress.NONE);
    }

    /** Writes the report of runs already scanned, under {@code head}. */
    static Written write(ResultsScan scan, List<String> sourceNames, Path markdown, TrajectoryRenderer renderer,
            ReportMarkdown.Header head, ReportProgress progress) {
        Objects.requireNonNull(renderer, "renderer");
        Path plotDir = plotDir(markdown);
        String linkPrefix = plotDir.getFileName().toString() + "/";
        Map<String, Path> written = new LinkedHashMap<>();
        Map<String, String> failed = new LinkedHashMap<>();
        ReportMarkdown text = new ReportMarkdown(scan, sourceNames, new ReportMarkdown.PlotLinks() {
            @Override
            public Optional<String> link(String name) {
                return written.containsKey(name) ? Optional.of(linkPrefix + name) : Optional.empty();
            }

            @Override
            public Optional<String> failure(String name) {
                return Optional.ofNullable(failed.get(name));
            }
        }, head);
        Map<Configuration, ConfigurationSummary> summaries = text.summaries();
        String report = markdown.getFileName().toString();
        int index = 0;
        for (ConfigurationSummary s : summaries.values()) {
            Configuration c = s.configuration();
            progress.drawing(report, index++, summaries.size(), c.slug());
            String title = c.slug() + " (" + s.runs().size() + (s.runs().size() == 1 ? " seed)" : " seeds)");
            draw(plotDir, rewardPlot(c), written, failed,
                    p -> Plots.rewardCurve(title + ": training reward", s.results(), s.window(), p));
            draw(plotDir, actionsPlot(c), written, failed,
                    p -> Plots.actionCurves(title + ": training actions", s.results(), s.window(), p));
            RunResult first = s.first();
            if (!first.testTrajectories().isEmpty()) {
                draw(plotDir, trajectoryPlot(c), written, failed,
                        p -> renderer.render(first, p));
            }
            if (s.hasAttention()) {
                draw(plotDir, attentionPlot(c), written, failed, p -> Plots.attention(c.slug() + ", seed "
                        + first.seed() + ": salience map and winner, test run 0", first.attention(), p));
            }
        }
        progress.drawing(report, summaries.size(), summaries.size(), "the comparisons of state modes");
        for (Experiment e : Experiment.thesis()) {
            if (!e.attentive()) {
                continue;
            }
            Map<String, List<RunResult>> groups = new LinkedHashMap<>();
            int episodes = Integer.MAX_VALUE;
            int window = 0;
            List<Configuration> of = new ArrayList<>();
            for (io.github.conaim.learning.NamedEncoder m : e.modes()) {
                of.add(new Configuration(e, m));
            }
            of.add(new Configuration(e.baseline(), StateMode.SONAR));
            for (Configuration c : of) {
                ConfigurationSummary s = summaries.get(c);
                if (s != null) {
                    String label = c.experiment() == e ? ReportMarkdown.modeName(c.mode())
                            : "non-attentive (" + c.experiment() + ")";
                    groups.put(label, s.results());
                    episodes = Math.min(episodes, s.episodes());
                    window = Math.max(window, s.first().config().protocol().windowSize());
                }
            }
            if (groups.size() >= 2) {
                int w = AcrossSeeds.effectiveWindow(window, episodes);
                draw(plotDir, comparisonPlot(e), written, failed, p -> Plots.rewardComparison(e
                        + " (" + e.scene() + " scene): training reward by state mode", groups, w, p));
            }
        }
        removeStalePlots(plotDir, written.keySet());
        String md = text.render() + beyondTheThesis(markdown);
        AtomicFiles.writeString(markdown, md);
        LOG.debug("wrote {} with {} plots in {}", markdown, written.size(), plotDir);
        return new Written(markdown, plotDir, List.copyOf(written.values()),
                java.util.Collections.unmodifiableMap(new LinkedHashMap<>(failed)), scan.runs().size(),
                summaries.size(), scan.incomplete().size());
    }

    /** Draws one plot; a failure is reported in the markdown instead of stopping the report. */
    private static void draw(Path dir, String name, Map<String, Path> written, Map<String, String> failed,
            java.util.function.Consumer<Path> drawer) {
        Path file = dir.resolve(name);
        try {
            drawer.accept(file);
            written.put(name, file);
        } catch (RuntimeException e) {
            String why = e.getMessage() == null ? "drawing failed" : e.getMessage();
            LOG.warn("cannot draw {}: {}", file, why);
            LOG.debug("plot failure", e);
            failed.put(name, why);
        }
    }

    static void removeStalePlots(Path dir, java.util.Set<String> keep) {
        if (!Files.isDirectory(dir)) {
            return;
        }
        try (Stream<Path> files = Files.list(dir)) {
            for (Path f : files.collect(Collectors.toList())) {
                String n = f.getFileName().toString();
                if (OUR_PLOT.matcher(n).matches() && !keep.contains(n)
                        && !keep.contains(n.replaceFirst("\\.svg$", ".png"))) {
                    Files.deleteIfExists(f);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot clean " + dir + ": " + e.getMessage(), e);
        }
    }

    /** Name of the Piagetian experiments' report, written beside this one by {@code conaim piaget report}. */
    static final String PIAGET_REPORT = "reproduction-piaget.md";

    /**
     * The section pointing to the Piagetian experiments (Tables 5.1, 5.2), whose runs have their own
     * generated report beside this one; empty when there is none.
     */
    static String beyondTheThesis(Path markdown) {
        Path sibling = markdown.toAbsolutePath().resolveSibling(PIAGET_REPORT);
        if (!java.nio.file.Files.exists(sibling)) {
            return "";
        }
        return "## Beyond the thesis: Piagetian experiments\n\n"
                + "The touch, sound and object-tracking experiments of Tables 5.2 (substages 1-2) and 5.1 (substages 1-3),"
                + " designed with the methodology of Fig. 5.1, have their own runs and generated report: [" + PIAGET_REPORT
                + "](" + PIAGET_REPORT + ") (`scripts/conaim piaget run ALL`, then `scripts/conaim piaget report`).\n";
    }
}
