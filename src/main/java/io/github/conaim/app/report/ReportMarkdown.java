package io.github.conaim.app.report;

import static io.github.conaim.app.report.ReportFormat.estimateShort;
import static io.github.conaim.app.report.ReportFormat.f0;
import static io.github.conaim.app.report.ReportFormat.f1;
import static io.github.conaim.app.report.ReportFormat.f2;
import static io.github.conaim.app.report.ReportFormat.f3;
import static io.github.conaim.app.report.ReportFormat.thesisNumber;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.conaim.app.report.AcrossSeeds.Estimate;
import io.github.conaim.app.report.ThesisTable.Cell;
import io.github.conaim.app.report.ThesisTable.Row;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.IncompleteRun;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredRun;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Collectors;

/**
 * The text of {@code docs/reproduction.md}. Every statement is computed from the stored runs and
 * the thesis's numbers ({@link io.github.conaim.experiment.thesis.ThesisReference}); nothing is decided in
 * advance. The text holds no dates or absolute paths of its own, so the same runs give the same file.
 */
final class ReportMarkdown {

    /** The plots the report links, by name within the plot folder. */
    interface PlotLinks {
        /** @return the link (relative to the markdown) of plot {@code name}, if it was written */
        Optional<String> link(String name);

        /** @return why plot {@code name} is missing, if it failed */
        Optional<String> failure(String name);
    }

    /**
     * What the report says about where it comes from, above its own sections.
     *
     * @param title    the first heading's text
     * @param command  the command that writes it, as the reader would type it again
     * @param verdict  a paragraph right under the title (empty for none)
     * @param preamble markdown after the provenance line and before the first section (empty for none)
     */
    record Header(String title, String command, String verdict, String preamble) {

        /** The title, command and nothing more of a report written by {@code conaim report}. */
        static final Header DEFAULT = new Header(TITLE, "conaim report", "", "");
    }

    /** The report's title. */
    static final String TITLE = "Reproduction of the thesis's learning experiments (§7.5)";

    private static final ObjectMapper JSON = new ObjectMapper();

    private final ResultsScan scan;
    private final List<String> sources;
    private final PlotLinks plots;
    private final Header head;
    private final Map<Configuration, ConfigurationSummary> summaries = new LinkedHashMap<>();
    private final StringBuilder md = new StringBuilder();

    ReportMarkdown(ResultsScan scan, List<String> sources, PlotLinks plots) {
        this(scan, sources, plots, Header.DEFAULT);
    }

    ReportMarkdown(ResultsScan scan, List<String> sources, PlotLinks plots, Header head) {
        this.scan = scan;
        this.sources = List.copyOf(sources);
        this.plots = plots;
        this.head = head;
        scan.byConfiguration().forEach((c, runs) -> summaries.put(c, new ConfigurationSummary(c, runs)));
    }

    /** @return the configurations with complete runs, aggregated */
    Map<Configuration, ConfigurationSummary> summaries() {
        return summaries;
    }

    /**
     * @param present the configurations with runs
     * @return e.g. {@code 14 of the 14 configurations}, or with encoders beyond the thesis
     *         {@code 14 of the 14 configurations and 4 beyond the thesis}
     */
    static String ofConfigurations(java.util.Collection<Configuration> present) {
        long thesis = present.stream().filter(Configuration::thesis).count();
        long beyond = present.size() - thesis;
        return thesis + " of the " + Configuration.all().size() + " configurations"
                + (beyond > 0 ? " and " + beyond + " beyond the thesis" : "");
    }

    String render() {
        header();
        thesisTable();
        agreement();
        testPhase();
        training();
        trajectories();
        parameters();
        runs();
        missing();
        return md.toString();
    }

    // ------------------------------------------------------------------ sections

    private void header() {
        line("# " + head.title());
        line();
        if (!head.verdict().isEmpty()) {
            line(head.verdict());
            line();
        }
        line("Generated by `" + head.command() + "` from " + sources.stream().map(s -> "`" + s + "`")
                .collect(Collectors.joining(", ")) + ". Do not edit by hand: run the command again.");
        line();
        if (!head.preamble().isEmpty()) {
            md.append(head.preamble());
            if (!head.preamble().endsWith("\n\n")) {
                line();
            }
        }
        line(String.format(Locale.ROOT, "%d complete %s of %s; %d incomplete %s "
                + "(see [Missing runs](#missing-runs)).", scan.runs().size(), plural(scan.runs().size(), "run", "runs"),
                ofConfigurations(summaries.keySet()), scan.incomplete().size(),
                plural(scan.incomplete().size(), "folder", "folders")));
        line();
        line("Across seeds, a number is the mean ± sample standard deviation (n − 1) of one value per seed; "
                + "with one seed there is no spread to report. Training curves pool the seeds' episodes per "
                + "window (mean ± std over all of them), so with one seed they are the thesis's mean ± std per "
                + "window of episodes (Figs. 7.7–7.14).");
        line();
    }

    private void thesisTable() {
        List<Row> rows = ThesisTable.rows(summaries);
        line("## Test action counts against the thesis");
        line();
        line("Each cell: **ours** — the mean ± sample std across seeds of each seed's mean count over its greedy "
                + "test runs — / the thesis's value (SPEC §7). " + testLength());
        line();
        line("*Resolution:* the attentive rows count the experiment's rotate action. The non-attentive agent "
                + "(EXP01 in the static scene, EXP04 in the dynamic one) has no rotate action: its column counts its "
                + "turns, TURN_LEFT + TURN_RIGHT, and, as in the thesis, the same non-attentive value stands in both "
                + "rows of a scene.");
        line();
        StringBuilder head = new StringBuilder("| |");
        StringBuilder rule = new StringBuilder("|---|");
        for (String c : ThesisTable.COLUMNS) {
            head.append(' ').append(ThesisMeasure.columnHeading(c)).append(" |");
            rule.append("---|");
        }
        line(head.toString());
        line(rule.toString());
        for (Row r : rows) {
            StringBuilder sb = new StringBuilder("| " + r.experiment() + " " + r.actionLabel() + " |");
            for (Cell c : r.cells()) {
                sb.append(' ').append(c.ours().map(ReportFormat::estimateShort).orElse("not run")).append(" / ")
                        .append(thesisNumber(c.thesis())).append(" |");
            }
            line(sb.toString());
        }
        line();
        line("| row | column | configuration | counted | seeds | ours | thesis | ours / thesis |");
        line("|---|---|---|---|---|---|---|---|");
        for (Row r : rows) {
            for (Cell c : r.cells()) {
                Optional<Estimate> e = c.ours();
                line("| " + r.experiment() + " | " + c.heading() + " | " + c.configuration().slug() + " | "
                        + c.measure().label() + " | " + e.map(x -> String.valueOf(x.n())).orElse("0") + " | "
                        + e.map(ReportFormat::estimateShort).orElse("not run") + " | " + thesisNumber(c.thesis())
                        + " | " + (c.measured() ? f3(c.mean() / c.thesis()) : "n/a") + " |");
            }
        }
        line();
    }

    private String testLength() {
        Set<String> lengths = new LinkedHashSet<>();
        for (StoredRun r : scan.runs()) {
            var config = r.result().config();
            lengths.add(r.result().test().size() + " test " + plural(r.result().test().size(), "run", "runs")
                    + " of at most " + config.protocol().testMaxActions() + " actions");
        }
        if (lengths.isEmpty()) {
            return "";
        }
        return "Our runs: " + String.join("; ", lengths) + " per seed (thesis: 3 runs; their length of 3000 "
                + "actions is a resolution of the spec); counts grow with the length of the test runs.";
    }

    private void agreement() {
        List<Row> rows = ThesisTable.rows(summaries);
        line("## What agrees and what does not");
        line();
        line("Each statement below is computed from the numbers above and the thesis's table; a pair of "
                + "columns is *in the thesis's order* when our means differ in the same direction as the thesis's "
                + "values.");
        line();
        line("### Order of the columns");
        line();
        for (Row r : rows) {
            line("- " + AgreementStatements.ordering(r));
        }
        line();
        line("### The salience mode turns towards the winner most");
        line();
        for (Row r : rows) {
            if (r.experiment().agent() == Experiment.Agent.GO_TO_SALIENCE) {
                line("- " + AgreementStatements.salienceMost(r));
            }
        }
        line();
        line("### Magnitude");
        line();
        line("- " + AgreementStatements.ratios(rows));
        line();
        line("### Static against dynamic scene");
        line();
        staticDynamic();
        line();
        line("### Learning over the salience map against the sonar space");
        line();
        salienceVersusSonar();
        line();
        line("### Did training improve the reward?");
        line();
        learningProgress();
        line();
    }

    private void staticDynamic() {
        List<Configuration[]> pairs = new ArrayList<>();
        pairs.add(new Configuration[] {new Configuration(Experiment.EXP01, StateMode.SONAR),
            new Configuration(Experiment.EXP04, StateMode.SONAR)});
        for (Experiment[] p : new Experiment[][] {{Experiment.EXP02, Experiment.EXP05},
            {Experiment.EXP03, Experiment.EXP06}}) {
            for (io.github.conaim.learning.NamedEncoder m : p[0].modes()) {
                pairs.add(new Configuration[] {new Configuration(p[0], m), new Configuration(p[1], m)});
            }
        }
        int thesisFewer = 0;
        int oursFewer = 0;
        int oursPairs = 0;
        int rewardHigher = 0;
        List<String> exceptions = new ArrayList<>();
        for (Configuration[] p : pairs) {
            double ts = ThesisMeasure.of(p[0]).orElseThrow().thesisValue();
            double td = ThesisMeasure.of(p[1]).orElseThrow().thesisValue();
            if (td < ts) {
                thesisFewer++;
            }
            ConfigurationSummary s = summaries.get(p[0]);
            ConfigurationSummary d = summaries.get(p[1]);
            if (s == null || d == null) {
                continue;
            }
            oursPairs++;
            double ms = s.measure().orElseThrow().mean();
            double mdyn = d.measure().orElseThrow().mean();
            if (mdyn < ms) {
                oursFewer++;
            } else {
                exceptions.add(p[1].slug() + " " + f2(mdyn) + " vs " + p[0].slug() + " " + f2(ms));
            }
            if (d.trainReward().mean() > s.trainReward().mean()) {
                rewardHigher++;
            }
        }
        line("- Fewer counted actions in the test runs in the dynamic scene than in the static one: the thesis in "
                + thesisFewer + " of " + pairs.size() + " pairs of configurations; ours in "
                + (oursPairs == 0 ? "none: no pair has runs in both scenes"
                        : oursFewer + " of the " + oursPairs + " pairs with runs in both scenes"
                        + (exceptions.isEmpty() ? "" : " (not fewer: " + String.join(", ", exceptions) + ")"))
                + ".");
        line("- The thesis reports better training rewards in the dynamic set (from its figures, without numbers); "
                + (oursPairs == 0 ? "ours cannot be checked." : "our training mean reward is higher in the dynamic "
                        + "scene in " + rewardHigher + " of " + oursPairs + " pairs."));
    }

    private void salienceVersusSonar() {
        boolean any = false;
        for (Experiment e : Experiment.thesis()) {
            if (!e.attentive()) {
                continue;
            }
            ConfigurationSummary sal = summaries.get(new Configuration(e, StateMode.SALIENCE));
            ConfigurationSummary son = summaries.get(new Configuration(e, StateMode.SONAR));
            if (sal == null || son == null) {
                continue;
            }
            any = true;
            Estimate a = sal.testReward();
            Estimate b = son.testReward();
            double spread = Math.max(nanToZeroIfNone(a.sd()), nanToZeroIfNone(b.sd()));
            String verdict;
            if (Double.isNaN(a.sd()) && Double.isNaN(b.sd())) {
                verdict = "with one seed each, whether the difference exceeds the spread between seeds is not known";
            } else {
                verdict = "the difference, " + f2(Math.abs(a.mean() - b.mean())) + ", is "
                        + (Math.abs(a.mean() - b.mean()) <= spread ? "**within**" : "**larger than**")
                        + " the larger across-seed std (" + f2(spread) + ")";
            }
            line("- **" + e + "**: test mean reward over the salience map " + estimateShort(a) + " against "
                    + estimateShort(b) + " over the sonars (ratio " + f3(a.mean() / b.mean()) + "); " + verdict
                    + ".");
        }
        if (!any) {
            line("- No attentive experiment has runs in both the Salience and the Sonar mode: cannot be checked.");
        }
        line("- The salience state has 8 dimensions against the 8 + 180 = 188 of the sonars and the laser it is "
                + "computed from (the thesis's 95 % reduction); that is a property of the design, not a result.");
        line("- The thesis also notes erratic behaviour when no salience is in the scene; the stored runs do not "
                + "test that (it needs a scene without salience).");
    }

    private static double nanToZeroIfNone(double sd) {
        return Double.isNaN(sd) ? 0 : sd;
    }

    private void learningProgress() {
        if (summaries.isEmpty()) {
            line("- No runs.");
            return;
        }
        int rose = 0;
        List<String> not = new ArrayList<>();
        for (ConfigurationSummary s : summaries.values()) {
            double first = s.firstWindowReward().mean();
            double last = s.lastWindowReward().mean();
            if (last > first) {
                rose++;
            } else {
                not.add(s.configuration().slug() + " " + f2(first) + " → " + f2(last));
            }
        }
        line("- The mean training reward of the last window is above that of the first in " + rose + " of "
                + summaries.size() + " configurations" + (not.isEmpty() ? "" : "; not in " + String.join(", ", not))
                + ".");
    }

    private void testPhase() {
        line("## Test phase, every action");
        line();
        line("Per configuration: each action's mean count over the test runs, then the mean test reward, steps "
                + "and collision rate; all across seeds.");
        line();
        for (Experiment e : Experiment.thesis()) {
            List<ConfigurationSummary> of = summaries.values().stream()
                    .filter(s -> s.configuration().experiment() == e).toList();
            if (of.isEmpty()) {
                continue;
            }
            List<String> actions = RunResult.actionNames(e.actions());
            line("### " + e + " (" + e.scene() + " scene, " + e.agent().name().toLowerCase(Locale.ROOT).replace('_', '-')
                    + " agent)");
            line();
            line("| mode | seeds | " + String.join(" | ", actions) + " | reward | steps | collision rate |"
                    + (e.attentive() ? " no-winner cycles (test run 0) |" : ""));
            line("|---|---|" + "---|".repeat(actions.size() + 3) + (e.attentive() ? "---|" : ""));
            for (ConfigurationSummary s : of) {
                StringBuilder sb = new StringBuilder("| " + modeName(s.configuration().mode()) + " | "
                        + s.runs().size() + " |");
                for (Estimate x : s.testActionCounts()) {
                    sb.append(' ').append(estimateShort(x)).append(" |");
                }
                sb.append(' ').append(estimateShort(s.testReward())).append(" | ").append(estimateShort(s.testSteps()))
                        .append(" | ").append(estimateShort(s.testCollisionRate())).append(" |");
                if (e.attentive()) {
                    Estimate nw = s.noWinnerShare();
                    sb.append(' ').append(nw.n() == 0 ? "no trace" : estimateShort(nw)).append(" |");
                }
                line(sb.toString());
            }
            line();
        }
    }

    private void training() {
        line("## Training");
        line();
        if (summaries.isEmpty()) {
            line("No runs.");
            line();
            return;
        }
        line("| configuration | seeds | episodes | window | first window reward | last window reward "
                + "| mean reward | collision rate |");
        line("|---|---|---|---|---|---|---|---|");
        for (ConfigurationSummary s : summaries.values()) {
            line("| " + s.configuration().slug() + " | " + s.runs().size() + " | " + s.episodes() + " | "
                    + s.window() + " | " + estimateShort(s.firstWindowReward()) + " | episodes "
                    + s.lastWindowFirst() + "–" + (s.lastWindowFirst() + Math.min(s.window(), s.episodes()) - 1) + ": "
                    + estimateShort(s.lastWindowReward()) + " | " + estimateShort(s.trainReward()) + " | "
                    + estimateShort(s.trainCollisionRate()) + " |");
        }
        line();
        for (Experiment e : Experiment.thesis()) {
            image(ReproductionReport.comparisonPlot(e), e + ": training reward of each mode and of the non-attentive "
                    + "agent of the scene");
        }
        for (ConfigurationSummary s : summaries.values()) {
            String slug = s.configuration().slug();
            line("### " + slug);
            line();
            image(ReproductionReport.rewardPlot(s.configuration()), slug + " training reward");
            image(ReproductionReport.actionsPlot(s.configuration()), slug + " training actions");
        }
    }

    private void trajectories() {
        line("## Test trajectories and attention");
        line();
        if (summaries.isEmpty()) {
            line("No runs.");
            line();
            return;
        }
        line("For each configuration, the test runs of its lowest seed; for attentive agents, the salience map "
                + "and the winner over that seed's test run 0.");
        line();
        for (ConfigurationSummary s : summaries.values()) {
            String slug = s.configuration().slug();
            line("### " + slug + ", seed " + s.first().seed());
            line();
            image(ReproductionReport.trajectoryPlot(s.configuration()), slug + " test trajectories");
            if (s.configuration().experiment().attentive()) {
                if (s.hasAttention()) {
                    image(ReproductionReport.attentionPlot(s.configuration()), slug + " salience and winner");
                } else {
                    line("No attention trace was stored for this run.");
                    line();
                }
            }
        }
    }

    private void image(String name, String alt) {
        Optional<String> link = plots.link(name);
        if (link.isPresent()) {
            // the image links its SVG, for print
            line("[![" + alt + "](" + link.get() + ")](" + link.get().replaceFirst("\\.png$", ".svg") + ")");
            line();
        } else {
            plots.failure(name).ifPresent(why -> {
                line("*" + alt + ": the plot could not be drawn: " + why + "*");
                line();
            });
        }
    }

    private void parameters() {
        line("## Run parameters");
        line();
        if (scan.runs().isEmpty()) {
            line("No runs.");
            line();
            return;
        }
        // field → value → configurations (with seeds) that used it
        Map<String, Map<String, List<String>>> values = new LinkedHashMap<>();
        for (StoredRun r : scan.runs()) {
            JsonNode config;
            try {
                config = JSON.readTree(r.result().config().toJson());
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            for (Iterator<Map.Entry<String, JsonNode>> it = config.fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> f = it.next();
                values.computeIfAbsent(f.getKey(), k -> new LinkedHashMap<>())
                        .computeIfAbsent(f.getValue().toString(), k -> new ArrayList<>())
                        .add(r.result().slug() + "/seed-" + r.result().seed());
            }
        }
        line("The `config.json` of every run (ExperimentConfig); a field with several values lists who used each.");
        line();
        line("| parameter | value |");
        line("|---|---|");
        for (Map.Entry<String, Map<String, List<String>>> f : values.entrySet()) {
            Map<String, List<String>> v = f.getValue();
            if (v.size() == 1) {
                line("| " + f.getKey() + " | " + v.keySet().iterator().next() + " |");
            } else {
                line("| " + f.getKey() + " | " + v.entrySet().stream().map(x -> x.getKey() + " (" + x.getValue().size()
                        + " " + plural(x.getValue().size(), "run", "runs") + ": " + String.join(", ", x.getValue()) + ")")
                        .collect(Collectors.joining("; ")) + " |");
            }
        }
        line();
    }

    private void runs() {
        line("## Runs");
        line();
        if (scan.runs().isEmpty()) {
            line("No complete runs.");
            line();
            return;
        }
        double wall = 0;
        long cycles = 0;
        double straightWall = 0;
        long straightCycles = 0;
        int resumed = 0;
        line("| configuration | seed | episodes | test runs | resumed at | wall time, s | cycles | cycles/s | folder |");
        line("|---|---|---|---|---|---|---|---|---|");
        for (StoredRun r : scan.runs()) {
            RunResult x = r.result();
            wall += x.wallSeconds();
            cycles += x.totalCycles();
            if (x.resumedFromEpisode() > 0) {
                resumed++;
            } else {
                straightWall += x.wallSeconds();
                straightCycles += x.totalCycles();
            }
            line("| " + x.slug() + " | " + x.seed() + " | " + x.train().size() + " | " + x.test().size() + " | "
                    + (x.resumedFromEpisode() > 0 ? "episode " + x.resumedFromEpisode() : "—") + " | "
                    + f1(x.wallSeconds()) + " | " + x.totalCycles() + " | " + f0(x.cyclesPerSecond())
                    + (x.resumedFromEpisode() > 0 ? " (resumed)" : "") + " | `" + r.dir() + "` |");
        }
        line("| **total** | | | | | " + f1(wall) + " | " + cycles + " | "
                + f0(straightWall > 0 ? straightCycles / straightWall : Double.NaN) + (resumed > 0
                        ? " (runs not resumed)" : "") + " | |");
        line();
        line("Wall times are as each run measured them; runs in parallel overlap, so the total is the sum of the "
                + "runs' times, not the elapsed time of the batch."
                + (resumed > 0 ? " A resumed run's wall time covers only the part after its resume while its cycles "
                        + "count all of them, so its cycles/s is overstated and left out of the total's." : ""));
        line();
    }

    private void missing() {
        line("## Missing runs");
        line();
        List<String> notRun = new ArrayList<>();
        for (Configuration c : Configuration.all()) {
            if (!summaries.containsKey(c)) {
                notRun.add(c.slug());
            }
        }
        if (notRun.isEmpty() && scan.incomplete().isEmpty()) {
            line("None: every configuration has at least one complete run and no run folder is incomplete.");
            line();
            return;
        }
        if (!notRun.isEmpty()) {
            line("Configurations without a complete run: " + notRun.stream().map(s -> "`" + s + "`")
                    .collect(Collectors.joining(", ")) + ".");
            line();
        }
        if (!scan.incomplete().isEmpty()) {
            line("Incomplete run folders (left out of every number above):");
            line();
            line("| configuration | seed | folder | state |");
            line("|---|---|---|---|");
            for (IncompleteRun r : scan.incomplete()) {
                line("| " + r.configuration().slug() + " | " + r.seed() + " | `" + r.dir() + "` | "
                        + r.reason().replace("|", "\\|") + " |");
            }
            line();
        }
    }

    // ------------------------------------------------------------------ formatting

    private void line(String s) {
        md.append(s).append('\n');
    }

    private void line() {
        md.append('\n');
    }

    static String modeName(io.github.conaim.learning.NamedEncoder m) {
        return ThesisMeasure.columnHeading(m.name());
    }

    private static String plural(long n, String one, String many) {
        return n == 1 ? one : many;
    }
}
