package io.github.conaim.app.report;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.study.ProfileComparison;
import io.github.conaim.experiment.study.ProfileComparison.RunSet;
import io.github.conaim.experiment.study.ProfileComparison.Scored;
import io.github.conaim.experiment.study.TaskTable;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * The reproduction report of the runs of one or more parameter profiles, each set of runs scored
 * against the thesis by {@link ProfileComparison}.
 *
 * <p>One set: one report, {@link ReproductionReport}'s, with the verdict under its title and the
 * set's scores, cells with their intervals and test survival before its own sections. Several
 * sets: a summary at the given path (the verdict, the provenance of every set, the side-by-side
 * table of the thesis's 16 cells, the scores, the test survival) and, beside it, one detailed
 * report per set, {@code <stem>-<label>.md} with its plots in {@code <stem>-<label>/}, linked from
 * the summary; the summary draws no plot, so plots of an earlier one-set report in
 * {@code <stem>/} are removed.
 */
public final class ProfilesReport {

    /**
     * What was written.
     *
     * @param summary the summary (with one set, the report itself)
     * @param details the detailed report of each set, in the given order
     */
    public record Written(Path summary, List<ReproductionReport.Written> details) {

        /** Copies the list. */
        public Written {
            details = List.copyOf(details);
        }
    }

    private ProfilesReport() {
    }

    /** @return the detailed report of the set {@code label} beside {@code summary}: {@code <stem>-<label>.md} */
    public static Path detailPath(Path summary, String label) {
        String name = summary.getFileName().toString();
        String stem = name.endsWith(".md") ? name.substring(0, name.length() - 3) : name;
        return summary.resolveSibling(stem + "-" + label + ".md");
    }

    /**
     * Scores the sets and writes the report(s).
     *
     * @param sets     the runs, one set per profile (labels distinct)
     * @param command  the command that writes the report, named in its header
     * @param summary  the report's path
     * @param renderer draws the test trajectories
     * @return what was written
     * @throws IllegalArgumentException if there is no set, or two share a label
     */
    public static Written write(List<RunSet> sets, String command, Path summary, TrajectoryRenderer renderer) {
        return write(sets, command, summary, renderer, ReportProgress.NONE);
    }

    /**
     * {@link #write(List, String, Path, TrajectoryRenderer)}, telling {@code progress} as the figures
     * are drawn.
     *
     * @param progress told before each configuration's figures
     * @return what was written
     */
    public static Written write(List<RunSet> sets, String command, Path summary, TrajectoryRenderer renderer,
            ReportProgress progress) {
        return write(sets, command, summary, renderer, progress, Map.of());
    }

    /**
     * {@link #write(List, String, Path, TrajectoryRenderer, ReportProgress)} with the task scores of
     * the sets (from {@link TaskTable#of}): the headline names the agents that do the task best, and
     * the reports lead with the task table.
     *
     * @param tasks the task table of each set, by label; a set without one has no task scores
     * @return what was written
     */
    public static Written write(List<RunSet> sets, String command, Path summary, TrajectoryRenderer renderer,
            ReportProgress progress, Map<String, TaskTable> tasks) {
        Objects.requireNonNull(tasks, "tasks");
        Plotting.require();
        Objects.requireNonNull(renderer, "renderer");
        if (sets.isEmpty()) {
            throw new IllegalArgumentException("no runs to report");
        }
        Set<String> labels = new HashSet<>();
        for (RunSet s : sets) {
            if (!labels.add(s.label())) {
                throw new IllegalArgumentException("two sets of runs are named " + s.label());
            }
        }
        List<Scored> scored = new ArrayList<>();
        for (RunSet s : sets) {
            scored.add(ProfileComparison.score(s));
        }
        if (sets.size() == 1) {
            Scored only = scored.get(0);
            ReproductionReport.Written w = ReproductionReport.write(only.set().scan(), only.set().sources(), summary,
                    renderer, new ReportMarkdown.Header(ReportMarkdown.TITLE, command, SummaryMarkdown.headline(scored, tasks),
                            SummaryMarkdown.oneSet(only, tasks)), progress);
            return new Written(summary, List.of(w));
        }
        Map<String, String> links = new LinkedHashMap<>();
        List<ReproductionReport.Written> details = new ArrayList<>();
        String summaryName = summary.getFileName().toString();
        for (Scored s : scored) {
            Path detail = detailPath(summary, s.set().label());
            String back = SummaryMarkdown.headline(List.of(s), tasks) + "\n\nPart of [" + summaryName + "](" + summaryName
                    + "), which compares the profiles " + String.join(", ", sets.stream().map(RunSet::label).toList())
                    + "; here the runs of **" + s.set().label() + "** alone.";
            details.add(ReproductionReport.write(s.set().scan(), s.set().sources(), detail, renderer,
                    new ReportMarkdown.Header(ReportMarkdown.TITLE + ": " + s.set().label(), command, back,
                            SummaryMarkdown.oneSet(s, tasks)), progress));
            links.put(s.set().label(), detail.getFileName().toString());
        }
        ReproductionReport.removeStalePlots(ReproductionReport.plotDir(summary), Set.of());
        AtomicFiles.writeString(summary, SummaryMarkdown.render(scored, command, links, tasks)
                + ReproductionReport.beyondTheThesis(summary));
        return new Written(summary, details);
    }

    /** @return the configurations of the report's survival table: every one some set has, in SPEC order */
    static List<Configuration> survivalRows(List<Scored> scored) {
        List<Configuration> out = new ArrayList<>();
        for (Configuration c : Configuration.all()) {
            if (scored.stream().anyMatch(s -> s.survival(c).isPresent())) {
                out.add(c);
            }
        }
        // then the configurations beyond the thesis's 14 (attentional encoders), in the order first met
        for (Scored s : scored) {
            for (ProfileComparison.Survival v : s.survival()) {
                if (!out.contains(v.configuration())) {
                    out.add(v.configuration());
                }
            }
        }
        return out;
    }
}
