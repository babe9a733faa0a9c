package io.github.conaim.app.report;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.study.ProfileComparison;
import io.github.conaim.experiment.study.ProfileComparison.Cell;
import io.github.conaim.experiment.study.ProfileComparison.Provenance;
import io.github.conaim.experiment.study.ProfileComparison.Scored;
import io.github.conaim.experiment.study.ProfileComparison.Survival;
import io.github.conaim.experiment.study.ProfileComparison.Verdict;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.experiment.study.TaskScore;
import io.github.conaim.experiment.study.TaskTable;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.experiment.thesis.ThesisReference;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Collectors;

/**
 * The text of the profiles' summary ({@link ProfilesReport}): computed from the scores alone, with
 * no dates or absolute paths of its own, so the same runs and command give the same file.
 */
final class SummaryMarkdown {

    private SummaryMarkdown() {
    }

    // ------------------------------------------------------------------ the verdict

    /**
     * The one-line verdict: with several sets, which is closest to the thesis
     * ({@link ProfileComparison#closest}), then every set's scores; with one, its scores.
     */
    static String verdict(List<Scored> scored) {
        return thesisVerdict(scored) + beyond(scored, Map.of());
    }

    /** Pairs in order (of 24) at or above which, with C2 and C3 holding, a profile reproduces the thesis's table. */
    static final int REPRODUCED_PAIRS = 18;

    /**
     * The headline: in words, whether the thesis's table is reproduced; then which agent does the task
     * best by the task score, with the rule that ranks; then {@link #verdict(List)}'s scores.
     *
     * @param tasks the task scores of each set, by label (sets without one are left out of the task sentence)
     */
    static String headline(List<Scored> scored, Map<String, TaskTable> tasks) {
        StringBuilder sb = new StringBuilder();
        List<String> reproducing = new ArrayList<>();
        for (Scored s : scored) {
            Verdict v = s.verdict();
            if (v.pairsInOrder() >= REPRODUCED_PAIRS && v.c2().orElse(false) && v.c3().orElse(false)) {
                reproducing.add(s.set().label());
            }
        }
        String rule = "(a profile reproduces it when claims C2 and C3 hold and at least " + REPRODUCED_PAIRS + " of the "
                + ProfileComparison.PAIRS + " pairs are in the thesis's order)";
        if (reproducing.isEmpty()) {
            sb.append("**The thesis's table is not reproduced** under ").append(scored.size() == 1 ? "this profile"
                    : "any of these profiles").append(' ').append(rule).append(". ");
        } else {
            sb.append("**The thesis's table is reproduced** under ").append(String.join(" and ", reproducing)).append(' ')
                    .append(rule).append(". ");
        }
        sb.append(taskSentence(scored, tasks));
        return sb.append("\n\n").append(thesisVerdict(scored)).append(beyond(scored, tasks)).toString();
    }

    /** Which agents do the task best, by the task score, with the rule that ranks written in the sentence. */
    private static String taskSentence(List<Scored> scored, Map<String, TaskTable> tasks) {
        List<String> parts = new ArrayList<>();
        for (boolean attentive : new boolean[] {true, false}) {
            String bestLabel = null;
            TaskTable.Row best = null;
            for (Scored s : scored) {
                TaskTable t = tasks.get(s.set().label());
                Optional<TaskTable.Row> r = t == null ? Optional.empty() : t.best(attentive);
                if (r.isPresent() && (best == null || TaskTable.RANK.compare(r.get(), best) < 0)) {
                    best = r.get();
                    bestLabel = s.set().label();
                }
            }
            if (best != null) {
                TaskScore.Summary m = best.summary();
                parts.add(String.format(java.util.Locale.ROOT, "the best %s agent is **%s** under **%s**: task score"
                        + " median %.2f (IQR %.2f–%.2f), %.0f%% of seeds ≥ 0.5, forward share %.2f, collision rate %.2f",
                        attentive ? "attentive" : "non-attentive", best.configuration().slug(), bestLabel, m.median(),
                        m.q25(), m.q75(), 100 * m.shareAtLeast(TaskScore.GOOD), m.forwardShare(), m.collisionRate()));
            }
        }
        if (parts.isEmpty()) {
            return "";
        }
        return "On the task (explore without crashing; the task score of a seed is 0 for the untrained twin and 1 for"
                + " the reflex explorer, higher is better), ranked by the median task score over seeds (higher first),"
                + " then the collision rate (lower first), then the forward share (higher first), "
                + String.join("; ", parts) + ".";
    }

    /**
     * What the runs beyond the thesis's 14 configurations show, after the verdict: for each set and
     * each such configuration (an encoder beyond the thesis, or an experiment of one's own), the
     * median test actions and the collision rate; empty when there are none.
     */
    private static String beyond(List<Scored> scored, Map<String, TaskTable> tasks) {
        List<String> parts = new ArrayList<>();
        boolean ownExperiments = false;
        for (Scored s : scored) {
            for (ProfileComparison.Survival v : s.survival()) {
                if (!v.configuration().thesis()) {
                    ownExperiments |= !v.configuration().experiment().isThesis();
                    TaskTable t = tasks.get(s.set().label());
                    Optional<TaskTable.Row> r = t == null ? Optional.empty() : t.row(v.configuration());
                    parts.add(String.format(java.util.Locale.ROOT, "%s %s median %.0f actions, collision rate %.2f%s",
                            s.set().label(), v.configuration().slug(), v.medianActions(), v.collisionRate(),
                            r.map(x -> String.format(java.util.Locale.ROOT, ", forward share %.2f, task score median %.2f",
                                    x.summary().forwardShare(), x.summary().median())).orElse("")));
                }
            }
        }
        String what = ownExperiments ? " Beyond the thesis (other encoders, experiments of one's own): "
                : " Beyond the thesis (attentional encoders): ";
        return parts.isEmpty() ? "" : what + String.join("; ", parts) + ".";
    }

    private static String thesisVerdict(List<Scored> scored) {
        StringBuilder sb = new StringBuilder("**Verdict:** ");
        if (scored.size() == 1) {
            Scored s = scored.get(0);
            return sb.append("**").append(s.set().label()).append("**").append(notTheProfiles(s)).append(": ")
                    .append(scores(s.verdict())).append('.').toString();
        }
        List<Scored> best = ProfileComparison.closest(scored);
        sb.append("closest to the thesis: ").append(best.stream().map(s -> "**" + s.set().label() + "**")
                .collect(Collectors.joining(" and "))).append(best.size() > 1 ? " (tied)" : "").append(" — ");
        List<String> parts = new ArrayList<>();
        for (Scored s : scored) {
            parts.add(s.set().label() + notTheProfiles(s) + ": " + scores(s.verdict()));
        }
        return sb.append(String.join("; ", parts)).append('.').toString();
    }

    /** A warning when a profile's folder holds runs made with other parameters than the profile's. */
    private static String notTheProfiles(Scored s) {
        return s.set().profile().isPresent() && !s.provenance().profileMismatch().isEmpty()
                ? " (runs not made with the profile's parameters)" : "";
    }

    /** e.g. {@code 15 of 24 pairs in the thesis's order, RMS 0.84 over 16 cells, C2 holds, C3 does not hold}. */
    static String scores(Verdict v) {
        StringBuilder sb = new StringBuilder();
        sb.append(v.pairsInOrder()).append(" of ").append(ProfileComparison.PAIRS).append(" pairs in the thesis's order");
        if (v.pairsMeasured() < ProfileComparison.PAIRS) {
            sb.append(" (").append(v.pairsMeasured()).append(" measurable)");
        }
        sb.append(", RMS ").append(ReportFormat.f2(v.rms())).append(" over ");
        if (v.cellsMeasured() < ProfileComparison.CELLS) {
            sb.append(v.cellsMeasured()).append(" of ");
        }
        sb.append(ProfileComparison.CELLS).append(" cells, C2 ").append(claim(v.c2())).append(", C3 ")
                .append(claim(v.c3()));
        return sb.toString();
    }

    private static String claim(Optional<Boolean> c) {
        return c.map(b -> b ? "holds" : "does not hold").orElse("not scored");
    }

    // ------------------------------------------------------------------ documents

    /** The summary of several sets, linking each set's detailed report ({@code links}: label → file). */
    static String render(List<Scored> scored, String command, Map<String, String> links, Map<String, TaskTable> tasks) {
        StringBuilder md = new StringBuilder();
        md.append("# ").append(ReportMarkdown.TITLE).append(": profiles ")
                .append(scored.stream().map(s -> s.set().label()).collect(Collectors.joining(", "))).append("\n\n");
        md.append(headline(scored, tasks)).append("\n\n");
        md.append("Generated by `").append(command).append("` from the runs listed below. Do not edit by hand: run the"
                + " command again.\n\n");
        md.append(taskTable(scored, tasks));
        md.append(provenance(scored, links));
        md.append(definition());
        md.append(scoreTable(scored));
        md.append(cellTable(scored));
        md.append(survivalTable(scored, tasks));
        return md.toString();
    }

    /** What a one-set report carries before its own sections. */
    static String oneSet(Scored s, Map<String, TaskTable> tasks) {
        List<Scored> one = List.of(s);
        return taskTable(one, tasks) + provenance(one, Map.of()) + definition() + scoreTable(one) + cellTable(one)
                + survivalTable(one, tasks);
    }

    /** The task scores per profile and configuration, the first table of a report. */
    static String taskTable(List<Scored> scored, Map<String, TaskTable> tasks) {
        StringBuilder md = new StringBuilder("## The task: exploring without crashing\n\n");
        md.append("Per profile and configuration, each seed's test runs scored against the untrained twin (0) and the"
                + " reflex explorer (1) on the same start poses: the task score (area covered up to the first collision,"
                + " averaged per seed; higher is better) as the median over seeds with its interquartile range, the"
                + " share of seeds scoring ≥ 0.5, the forward share pooled over each seed's test actions (mean over"
                + " seeds) and the collision rate (collided test runs, mean over seeds; lower is better).\n\n");
        md.append("| profile | configuration | task score median (IQR) | seeds ≥ 0.5 | forward share | collision rate"
                + " |\n|---|---|---|---:|---:|---:|\n");
        int n = 0;
        for (Scored s : scored) {
            TaskTable t = tasks.get(s.set().label());
            if (t == null) {
                continue;
            }
            for (TaskTable.Row r : t.rows()) {
                TaskScore.Summary m = r.summary();
                md.append(String.format(java.util.Locale.ROOT, "| %s | %s | %s (%s–%s) | %.2f | %.2f | %.2f |%n",
                        s.set().label(), r.configuration().slug(), ReportFormat.f2(m.median()), ReportFormat.f2(m.q25()),
                        ReportFormat.f2(m.q75()), m.shareAtLeast(TaskScore.GOOD), m.forwardShare(), m.collisionRate()));
                n++;
            }
        }
        for (Scored s : scored) {
            TaskTable t = tasks.get(s.set().label());
            if (t != null) {
                for (Map.Entry<Configuration, String> u : t.unscored().entrySet()) {
                    md.append(n == 0 ? "" : "\n").append("Not scored: ").append(s.set().label()).append(' ')
                            .append(u.getKey().slug()).append(" (").append(u.getValue()).append(").\n");
                    n++;
                }
            }
        }
        return n == 0 ? "" : md.append('\n').toString();
    }

    // ------------------------------------------------------------------ sections

    private static String provenance(List<Scored> scored, Map<String, String> links) {
        StringBuilder md = new StringBuilder("## Runs compared\n\n");
        for (Scored s : scored) {
            Provenance p = s.provenance();
            md.append("- **").append(s.set().label()).append("** — ")
                    .append(s.set().sources().stream().map(x -> "`" + x + "`").collect(Collectors.joining(", ")))
                    .append(": ").append(p.runs()).append(p.runs() == 1 ? " complete run" : " complete runs")
                    .append(" of ").append(ReportMarkdown.ofConfigurations(s.set().scan().byConfiguration().keySet()));
            if (p.incomplete() > 0) {
                md.append(" (").append(p.incomplete()).append(" incomplete, left out)");
            }
            if (p.runs() > 0) {
                md.append("; ").append(p.seeds().size() == 1 ? "seed " : "seeds ").append(seeds(p.seeds()))
                        .append("; ").append(p.episodes().stream().map(String::valueOf).collect(Collectors.joining(
                                " or "))).append(" training episodes; ").append(String.join(" or ", p.testProtocols()));
            }
            md.append("; parameters: ");
            if (s.set().profile().isEmpty()) {
                md.append("no profile's (the folder's name is no profile label and its runs' parameters are not"
                        + " exactly one profile's)");
            } else if (p.profileMismatch().isEmpty()) {
                md.append("the ").append(s.set().profile().get().label()).append(" profile's");
            } else {
                md.append("**not** the ").append(s.set().profile().get().label()).append(" profile's (stored vs the"
                        + " profile's: ").append(mismatch(p.profileMismatch())).append(')');
            }
            String link = links.get(s.set().label());
            if (link != null) {
                md.append(". Details, plots and every run: [").append(link).append("](").append(link).append(')');
            }
            md.append(".\n");
        }
        md.append('\n');
        return md.toString();
    }

    /** {@code maxActions: 100 vs 700 (in 70 runs); ...}: stored value, then the profile's. */
    private static String mismatch(Map<String, Integer> diffs) {
        List<String> out = new ArrayList<>();
        for (Map.Entry<String, Integer> d : diffs.entrySet()) {
            out.add(d.getKey() + " (in " + d.getValue() + (d.getValue() == 1 ? " run)" : " runs)"));
        }
        return String.join("; ", out);
    }

    /** {@code 1–5}, {@code 1–2}, {@code 1, 3, 4}, {@code 7}. */
    static String seeds(Set<Long> seeds) {
        List<Long> s = new ArrayList<>(seeds);
        if (s.size() > 1 && s.get(s.size() - 1) - s.get(0) == s.size() - 1) {
            return s.get(0) + "–" + s.get(s.size() - 1);
        }
        return s.stream().map(String::valueOf).collect(Collectors.joining(", "));
    }

    private static String definition() {
        return "## How the verdict is scored\n\n"
                + "As the learning study's protocol (`docs/study-protocol.md`) scores a setting, over the"
                + " thesis's whole table (rows EXP02, EXP05, EXP03, EXP06; columns Salience, Sonar, Salience + Sonar,"
                + " non-attentive; each cell the mean over seeds of each seed's mean count over its test runs):\n\n"
                + "- **pairs in order**: in each row, each of the 6 pairs of cells is in the thesis's order when our"
                + " means differ in the same direction as the thesis's values (a tie of ours is out of order); "
                + ProfileComparison.PAIRS + " pairs in all;\n"
                + "- **RMS**: the root mean square of ln((ours + 1) / (thesis + 1)) over the " + ProfileComparison.CELLS
                + " cells (0 is the thesis's numbers exactly; 0.69 is a factor of 2 throughout);\n"
                + "- **C2**: EXP02-salience rotates towards the winner more than EXP02-sonar and EXP02-salience-sonar"
                + " rotate and than EXP01 turns (TURN_LEFT + TURN_RIGHT): three one-sided Mann–Whitney U tests over the"
                + " test runs pooled across seeds, each p < 0.05;\n"
                + "- **C3**: the mean test reward of EXP02-salience is at least " + ProfileComparison.C3_SHARE
                + " × EXP02-sonar's (test runs pooled across seeds).\n\n"
                + "C1 and C4 need untrained twins, which a reproduction does not run. Cells without runs are left out"
                + " (the counts then say how many were measurable); a claim whose configurations have no test run is"
                + " *not scored*. The closest profile is ranked as the protocol ranks settings, restricted to these"
                + " scores: claims C2–C3 held (more first), then pairs in order (more first), then RMS (lower first).\n\n";
    }

    private static String scoreTable(List<Scored> scored) {
        StringBuilder md = new StringBuilder("## Scores against the thesis\n\n");
        md.append("| profile | pairs in order (of " + ProfileComparison.PAIRS + ") | pairs measurable | cells measured (of "
                + ProfileComparison.CELLS + ") | RMS | C2 | C3 |\n|---|---|---|---|---|---|---|\n");
        for (Scored s : scored) {
            Verdict v = s.verdict();
            md.append("| ").append(s.set().label()).append(" | ").append(v.pairsInOrder()).append(" | ")
                    .append(v.pairsMeasured()).append(" | ").append(v.cellsMeasured()).append(" | ")
                    .append(ReportFormat.f3(v.rms())).append(" | ").append(claim(v.c2())).append(" | ")
                    .append(claim(v.c3())).append(" |\n");
        }
        md.append('\n');
        return md.toString();
    }

    private static String cellTable(List<Scored> scored) {
        StringBuilder md = new StringBuilder("## The thesis's table, side by side\n\n");
        md.append("Per profile: the mean across seeds with its " + Intervals.BOOTSTRAP + " [low, high], which"
                + " stays within the seeds' range, so never below 0 (none with one seed), then each seed's value (its mean count over its test runs), in seed order. The attentive"
                + " rows count the row's rotate action; the non-attentive column counts TURN_LEFT + TURN_RIGHT of the"
                + " scene's non-attentive agent (EXP01 static, EXP04 dynamic), the same runs in both rows of a scene,"
                + " as in the thesis.\n\n");
        StringBuilder head = new StringBuilder("| row | column | thesis |");
        StringBuilder rule = new StringBuilder("|---|---|---|");
        for (Scored s : scored) {
            head.append(' ').append(s.set().label()).append(": mean [95% CI] | ").append(s.set().label())
                    .append(": per seed |");
            rule.append("---|---|");
        }
        md.append(head).append('\n').append(rule).append('\n');
        for (Experiment row : ProfileComparison.ROWS) {
            for (String column : ProfileComparison.COLUMNS) {
                Cell first = scored.get(0).cell(row, column);
                md.append("| ").append(row).append(" | ").append(ThesisMeasure.columnHeading(column));
                if (column.equals(ThesisReference.NON_ATTENTIVE)) {
                    md.append(" (").append(first.configuration().experiment()).append(')');
                }
                md.append(" | ").append(ReportFormat.thesisNumber(first.thesis())).append(" |");
                for (Scored s : scored) {
                    Cell c = s.cell(row, column);
                    md.append(' ').append(c.measured() ? ci(Intervals.bootstrapMean(c.perSeed())) : "not run").append(" | ")
                            .append(c.measured() ? values(c.perSeed()) : "—").append(" |");
                }
                md.append('\n');
            }
        }
        md.append('\n');
        return md.toString();
    }

    private static String survivalTable(List<Scored> scored, Map<String, TaskTable> tasks) {
        StringBuilder md = new StringBuilder("## Test survival, collisions and reward\n\n");
        md.append("Per profile and configuration, over the test runs of every seed: the median actions per test run"
                + " (the values are two-peaked: a run lasts to its limit or ends at an early collision) with how many"
                + " runs reached the limit without colliding, the share of test runs that collided with its "
                + Intervals.WILSON + ", and the test reward (which a collision penalty can make negative): the mean"
                + " across seeds of each seed's mean reward per test run, with its 95% Student-t interval"
                + (tasks.isEmpty() ? "" : "; beside them the task score (median over seeds) and the pooled forward share"
                + " of the task table, since survival and reward alone count standing still and spinning") + ".\n\n");
        StringBuilder head = new StringBuilder("| configuration |");
        StringBuilder rule = new StringBuilder("|---|");
        for (Scored s : scored) {
            String l = s.set().label();
            head.append(' ').append(l).append(": median actions (full length) | ").append(l).append(": collided | ")
                    .append(l).append(": test reward, mean [95% CI] |");
            rule.append("---|---|---|");
            if (!tasks.isEmpty()) {
                head.append(' ').append(l).append(": task score | ").append(l).append(": forward share |");
                rule.append("---|---|");
            }
        }
        md.append(head).append('\n').append(rule).append('\n');
        for (Configuration c : ProfilesReport.survivalRows(scored)) {
            md.append("| ").append(c.slug()).append(" |");
            for (Scored s : scored) {
                Optional<Survival> v = s.survival(c);
                if (v.isEmpty()) {
                    md.append(tasks.isEmpty() ? " not run | | |" : " not run | | | | |");
                    continue;
                }
                Survival x = v.get();
                md.append(' ').append(ReportFormat.f0(x.medianActions())).append(" (").append(x.fullLength())
                        .append(" of ").append(x.testRuns()).append(") | ").append(ci(Intervals.wilson(
                                (int) Math.round(x.collisionRate() * x.testRuns()), x.testRuns())))
                        .append(" | ").append(x.reward().n() == 0 ? "none (no test run)" : ci(x.reward())).append(" |");
                if (tasks.isEmpty()) {
                    continue;
                }
                TaskTable t = tasks.get(s.set().label());
                Optional<TaskTable.Row> r = t == null ? Optional.empty() : t.row(c);
                md.append(' ').append(r.map(y -> ReportFormat.f2(y.summary().median())).orElse("–")).append(" | ")
                        .append(r.map(y -> ReportFormat.f2(y.summary().forwardShare())).orElse("–")).append(" |");
            }
            md.append('\n');
        }
        md.append('\n');
        return md.toString();
    }

    /** {@code 60.00 [-67.06, 187.06]}, or {@code 60.00} without an interval. */
    static String ci(Statistics.Estimate e) {
        String m = ReportFormat.f2(e.value());
        return Double.isNaN(e.low()) ? m : m + " [" + ReportFormat.f2(e.low()) + ", " + ReportFormat.f2(e.high())
                + "]";
    }

    /** {@code 50.00, 70.00}. */
    static String values(double[] v) {
        List<String> out = new ArrayList<>();
        for (double x : v) {
            out.add(ReportFormat.f2(x));
        }
        return String.join(", ", out);
    }
}
