package io.github.conaim.app.cli;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.ExperimentId;
import io.github.conaim.experiment.Job;
import io.github.conaim.experiment.Reproduction;
import io.github.conaim.experiment.RunResult;
import io.github.conaim.app.report.ReproductionReport;
import io.github.conaim.app.report.TrajectoryRenderer;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** Reproduces the thesis: the 14 configurations of EXP01–EXP06 over several seeds, and the report. */
@Command(name = "reproduce",
        header = "Reproduce EXP01-EXP06 over several seeds and write the report.", mixinStandardHelpOptions = true,
        description = {"Run EXP01-EXP06 (14 configurations) over several seeds and write the reproduction report.",
            "Runs go in parallel into OUT/<EXP-mode>/seed-<n>/; the report (OUT/reproduction.md, plots in"
                + " OUT/reproduction/) compares them with the thesis. Tracked files are rewritten only with"
                + " --update-docs, which writes the report to " + ReproduceCommand.DOCS_REPORT + " instead.",
            "--quick is a reduced run: one seed, 100 episodes per configuration, into results/quick."})
final class ReproduceCommand implements Callable<Integer> {

    /** Episodes per configuration of {@code --quick}. */
    static final int QUICK_EPISODES = 100;
    /** The report's name in the results folder when neither --report nor --update-docs is given. */
    static final String REPORT_NAME = "reproduction.md";
    /** Where {@code report} writes by default. */
    static final String RESULTS_REPORT = "results/" + REPORT_NAME;
    /** The committed report, written only with {@code --update-docs}. */
    static final String DOCS_REPORT = "docs/" + REPORT_NAME;

    @Option(names = "--quick", description = "Reduced run: 1 seed, " + QUICK_EPISODES + " episodes, results/quick.")
    boolean quick;

    @Option(names = "--seeds", paramLabel = "N", description = "Seeds per configuration (default 5; 1 with --quick).")
    Integer seeds;

    @Option(names = "--first-seed", paramLabel = "N", defaultValue = "1",
            description = "First seed (default ${DEFAULT-VALUE}); seeds are consecutive.")
    long firstSeed;

    @Option(names = "--jobs", paramLabel = "N", description = "Runs in parallel (default: the number of cores).")
    Integer jobs;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Results root (default results, or results/quick with --quick).")
    Path out;

    @Option(names = "--report", paramLabel = "FILE",
            description = "The report to write (default OUT/" + REPORT_NAME + "); its plots go to a folder of the"
                    + " same name beside it.")
    Path report;

    @Option(names = "--update-docs",
            description = "Write the report to the committed " + DOCS_REPORT + " (and its plots) instead.")
    boolean updateDocs;

    @Option(names = "--no-report", description = "Run the jobs only.")
    boolean noReport;

    @Option(names = "--only", paramLabel = "EXP", split = ",",
            description = "Only these experiments, e.g. --only EXP01,EXP02.")
    List<String> only;

    @Option(names = "--list-jobs",
            description = "Print one 'conaim run' command per job, for a batch scheduler, and exit; merge with 'conaim report'.")
    boolean listJobs;

    @Mixin
    RunOptions options;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        int n = seeds != null ? seeds : quick ? 1 : 5;
        Path root = out != null ? out : quick ? Path.of("results", "quick") : Path.of("results");
        ExperimentConfig p = options.parameters(quick ? QUICK_EPISODES : null);
        Path md = reportPath(report, updateDocs, root.resolve(REPORT_NAME));
        if (noReport && (report != null || updateDocs)) {
            throw new InputException("--no-report writes no report: drop --report and --update-docs");
        }
        if (firstSeed < 0) {
            throw new IllegalArgumentException("--first-seed must not be negative, got " + firstSeed);
        }
        Job.checkSeeds(firstSeed, n);
        List<Job> all = Job.sweep(configurations(), n, firstSeed);
        PrintWriter stdout = spec.commandLine().getOut();
        if (listJobs) {
            for (Job j : all) {
                stdout.println("scripts/conaim run " + j.configuration().experiment() + " --mode "
                        + j.configuration().mode().name().toLowerCase(Locale.ROOT).replace('_', '-') + " --seed "
                        + j.seed() + " --out " + Shell.quote(root.toString()) + passEpisodes(p)
                        + options.passThrough() + " --no-progress");
            }
            stdout.flush();
            return ConaimCli.EXIT_OK;
        }
        int threads = jobs != null ? jobs : Runtime.getRuntime().availableProcessors();
        if (threads <= 0) {
            throw new IllegalArgumentException("--jobs must be positive, got " + threads);
        }
        PathGuard guard = options.guard().outputFolder("--out", root);
        if (!noReport) {
            String option = report != null ? "--report" : updateDocs ? "--update-docs" : "--out";
            guard.outputFile(option, md).outputFolder(option + " (its plots)", ReproductionReport.plotDir(md));
        }
        long t0 = System.nanoTime();
        List<RunResult> results;
        try (ProgressReporter bar = new ProgressReporter("reproduce", all, p.episodes, p.testRuns,
                !options.noProgress, System.err)) {
            results = new Reproduction(p, root, options.resume).runAll(all, threads, bar);
        }
        double wall = (System.nanoTime() - t0) / 1e9;
        long cycles = 0;
        for (RunResult r : results) {
            stdout.println(RunCommand.summary(r));
            cycles += r.cyclesRun(); // a resumed run's earlier cycles took other processes' time
        }
        stdout.printf(Locale.ROOT, "%d runs (%d already complete) in %.1f s with %d jobs: %d cycles, %.0f cycles/s%n",
                all.size(), all.size() - results.size(), wall, threads, cycles, cycles / Math.max(1e-9, wall));
        stdout.println("wrote " + root + " (" + results.size() + " runs)");
        if (!noReport) {
            ReproductionReport.Written w = ReproductionReport.write(List.of(root), md, TrajectoryRenderer.discover());
            stdout.println("wrote " + w.markdown() + " and " + w.plots().size() + " plots in " + w.plotDir());
        }
        stdout.flush();
        return ConaimCli.EXIT_OK;
    }

    /**
     * @return the report file: {@code explicit} if given, the committed docs with
     *         {@code updateDocs}, else {@code fallback} (under the results folder)
     * @throws InputException when both {@code explicit} and {@code updateDocs} are given
     */
    static Path reportPath(Path explicit, boolean updateDocs, Path fallback) {
        if (explicit != null && updateDocs) {
            throw new InputException("--report " + explicit + " and --update-docs: give one of them");
        }
        return explicit != null ? explicit : updateDocs ? Path.of(DOCS_REPORT) : fallback;
    }

    /** With --quick the episode count is not the default, so the listed commands must carry it. */
    private String passEpisodes(ExperimentConfig p) {
        return quick && options.episodes == null && options.config == null ? " --episodes " + p.episodes : "";
    }

    private List<Configuration> configurations() {
        if (only == null || only.isEmpty()) {
            return Configuration.all();
        }
        Set<ExperimentId> wanted = new LinkedHashSet<>();
        for (String s : only) {
            wanted.add(ExperimentId.parse(s));
        }
        List<Configuration> out = new ArrayList<>();
        for (Configuration c : Configuration.all()) {
            if (wanted.contains(c.experiment())) {
                out.add(c);
            }
        }
        return out;
    }
}
