package io.github.conaim.app.cli;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.study.Job;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.study.ProfileComparison;
import io.github.conaim.experiment.study.Reproduction;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.app.report.Plotting;
import io.github.conaim.app.report.ProfilesReport;
import io.github.conaim.app.report.ReproductionReport;
import io.github.conaim.app.report.TrajectoryRenderer;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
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
        description = {"Run EXP01-EXP06 (14 configurations) over several seeds for each parameter profile and write the"
                + " reproduction report.",
            "Runs go in parallel into OUT/<profile>/<EXP-mode>/seed-<n>/, one folder per profile (default: the"
                + " main job's profiles, ${bundle:defaults.main-job}, each into OUT/<profile>). The report (OUT/reproduction.md, plots in"
                + " OUT/reproduction/) opens with a one-line verdict and compares the runs with the thesis; with several"
                + " profiles it is a summary, side by side, and each profile's detailed report is written beside it as"
                + " reproduction-<profile>.md. Tracked files are rewritten only with --update-docs, which writes the"
                + " report to " + ReproduceCommand.DOCS_REPORT + " instead.",
            "--quick is a reduced run: one seed, 100 episodes per configuration, into results/quick."},
        exitCodeListHeading = "Exit codes:%n",
        exitCodeList = {"0:done", "1:failure", "2:bad arguments or input: a bad option value or parameter file, or a"
                + " results folder holding runs made with other parameters"})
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

    @Option(names = "--seeds", converter = Counts.Seeds.class, paramLabel = "N", description = "Seeds per configuration (default 5; 1 with --quick).")
    Integer seeds;

    @Option(names = "--first-seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED,
            description = "First seed (default ${DEFAULT-VALUE}); seeds are consecutive.")
    long firstSeed;

    @Option(names = "--jobs", converter = Counts.Jobs.class, paramLabel = "N", description = "Runs in parallel (default: the number of cores).")
    Integer jobs;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Results root (default results, or results/quick with --quick): each profile's runs go to"
                    + " OUT/<profile>, or to OUT itself when its last name is the profile's.")
    Path out;

    @Option(names = "--report", paramLabel = "FILE",
            description = "The report to write (default OUT/" + REPORT_NAME + "); its plots go to a folder of the"
                    + " same name beside it; with several profiles it is a summary, and each profile's report goes"
                    + " beside it as <name>-<profile>.md.")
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

    @Option(names = "--profiles", paramLabel = "PROFILE", split = ",", converter = RunOptions.ProfileConverter.class,
            description = "Parameter profiles to run, each into OUT/<profile>/, e.g. --profiles spec,thesis"
                    + " (${COMPLETION-CANDIDATES}; default ${bundle:defaults.main-job}; --profile P is one profile).")
    List<Profile> profiles;

    @Mixin
    RunOptions options;

    @Mixin
    BodyOptions body;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        int n = seeds != null ? seeds : quick ? 1 : 5;
        Path root = out != null ? out : quick ? Path.of("results", "quick") : Path.of("results");
        List<Profile> chosen = profiles();
        List<ExperimentConfig> params = new ArrayList<>();
        for (Profile pr : chosen) {
            params.add(options.parameters(pr, quick ? QUICK_EPISODES : null));
        }
        Path md = reportPath(report, updateDocs, root.resolve(REPORT_NAME));
        if (noReport && (report != null || updateDocs)) {
            throw new InputException("--no-report writes no report: drop --report and --update-docs");
        }
        if (firstSeed < 0) {
            throw new IllegalArgumentException("--first-seed must not be negative, got " + firstSeed);
        }
        Job.checkSeeds(firstSeed, n);
        List<List<Job>> perProfile = new ArrayList<>();
        for (Profile pr : chosen) {
            perProfile.add(Job.sweep(pr.configurations(configurations()), n, firstSeed));
        }
        PrintWriter stdout = spec.commandLine().getOut();
        if (listJobs) {
            listJobs(stdout, root, chosen, params, perProfile);
            return ConaimCli.EXIT_OK;
        }
        boolean coppelia = body.coppelia();
        if (coppelia && jobs != null && jobs != 1) {
            throw new InputException("--jobs: one CoppeliaSim runs one job at a time, got " + jobs + " with --body coppelia");
        }
        int threads = jobs != null ? jobs : coppelia ? 1 : Runtime.getRuntime().availableProcessors();
        if (threads <= 0) {
            throw new IllegalArgumentException("--jobs must be positive, got " + threads);
        }
        PathGuard guard = options.guard().outputFolder("--out", root);
        if (!noReport) {
            Plotting.require(); // before any run, not after the last
            String option = report != null ? "--report" : updateDocs ? "--update-docs" : "--out";
            guard.outputFile(option, md).plotFolder(option + " (its plots)", ReproductionReport.plotDir(md));
        }
        List<Reproduction> reproductions = new ArrayList<>();
        List<BodyOptions.Opened> bodies = new ArrayList<>();
        for (int i = 0; i < chosen.size(); i++) {
            Profile pr = chosen.get(i);
            Reproduction r = new Reproduction(params.get(i), profileDir(root, pr), options.resume)
                    .withParameters(c -> options.parameters(pr, c, quick ? QUICK_EPISODES : null));
            bodies.add(body.apply(r));
            r.checkStored(perProfile.get(i)); // refuse a conflicting folder before any profile runs
            reproductions.add(r);
        }
        for (int i = 0; i < chosen.size(); i++) {
            Path dir = profileDir(root, chosen.get(i));
            ExperimentConfig p = params.get(i);
            List<Job> all = perProfile.get(i);
            long t0 = System.nanoTime();
            List<RunResult> results;
            String task = chosen.size() == 1 ? "reproduce" : "reproduce " + chosen.get(i).label();
            try (ProgressReporter bar = new ProgressReporter(task, all, p.episodes(), p.testRuns(), !options.noProgress,
                    System.err); BodyOptions.Opened opened = bodies.get(i)) {
                results = reproductions.get(i).runAll(all, threads, bar);
            } catch (io.github.conaim.coppelia.CoppeliaException.Lost e) {
                throw BodyOptions.lost(e);
            }
            printTotals(stdout, dir, all, results, threads, (System.nanoTime() - t0) / 1e9);
        }
        if (!noReport) {
            writeReport(stdout, root, chosen, md);
        }
        stdout.flush();
        return ConaimCli.EXIT_OK;
    }

    /** Prints one profile's runs, its totals, the runs found complete and skipped, and what it wrote. */
    private static void printTotals(PrintWriter stdout, Path dir, List<Job> all, List<RunResult> results, int threads,
            double wall) {
        long cycles = 0;
        for (RunResult r : results) {
            stdout.println(RunCommand.summary(r));
            cycles += r.cyclesRun(); // a resumed run's earlier cycles took other processes' time
        }
        stdout.printf(Locale.ROOT, "%s (%d already complete) in %.1f s with %s: %d cycles, %.0f cycles/s%n",
                Words.count(all.size(), "run"), all.size() - results.size(), wall, Words.count(threads, "job"), cycles,
                cycles / Math.max(1e-9, wall));
        if (results.size() < all.size()) {
            stdout.println(Words.skipped(Words.count(all.size() - results.size(), "run"), dir));
        }
        if (!results.isEmpty()) {
            stdout.println("wrote " + dir + " (" + Words.count(results.size(), "new run") + ")");
        }
        stdout.flush();
    }

    /** Prints one {@code run} command per job, for a batch scheduler. */
    private void listJobs(PrintWriter stdout, Path root, List<Profile> chosen, List<ExperimentConfig> params,
            List<List<Job>> perProfile) {
        for (int i = 0; i < chosen.size(); i++) {
            Profile pr = chosen.get(i);
            for (Job j : perProfile.get(i)) {
                stdout.println("scripts/conaim run " + j.configuration().experiment() + " --mode "
                        + j.configuration().mode().name().toLowerCase(Locale.ROOT).replace('_', '-') + " --seed "
                        + j.seed() + " --profile " + pr.label() + " --out "
                        + Shell.quote(profileDir(root, pr).toString()) + passEpisodes(params.get(i))
                        + options.passThroughWithoutProfile() + " --no-progress");
            }
        }
        stdout.flush();
    }

    /** Writes the report over the chosen profiles' folders. */
    private void writeReport(PrintWriter stdout, Path root, List<Profile> chosen, Path md) {
        List<ProfileComparison.RunSet> sets = new ArrayList<>();
        for (Profile pr : chosen) {
            Path dir = profileDir(root, pr);
            sets.add(new ProfileComparison.RunSet(pr.label(), Optional.of(pr), List.of(dir.toString()),
                    ResultsStore.scan(List.of(dir))));
        }
        ProfilesReport.Written w = ProfilesReport.write(sets, commandLine(), md, TrajectoryRenderer.discover(),
                ReportCommand.progress("reproduce", !options.noProgress, spec.commandLine().getErr(), System.nanoTime()),
                tasks(sets));
        printWritten(stdout, w);
    }

    /**
     * The task score of every set's runs: each run against its untrained twin and the reflex
     * explorer, made here on every processor (a test phase each, no training).
     */
    static java.util.Map<String, io.github.conaim.experiment.study.TaskTable> tasks(List<ProfileComparison.RunSet> sets) {
        java.util.Map<String, io.github.conaim.experiment.study.TaskTable> out = new java.util.LinkedHashMap<>();
        io.github.conaim.experiment.study.TaskReferences references = new io.github.conaim.experiment.study.TaskReferences();
        for (ProfileComparison.RunSet s : sets) {
            try {
                out.put(s.label(), io.github.conaim.experiment.study.TaskTable.of(s.scan(), references,
                        Runtime.getRuntime().availableProcessors()));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while scoring the task of " + s.label(), e);
            }
        }
        return out;
    }

    /** Prints what a report wrote: each detailed report with its plots, then a summary of several. */
    static void printWritten(PrintWriter stdout, ProfilesReport.Written w) {
        for (ReproductionReport.Written d : w.details()) {
            stdout.println("wrote " + d.markdown() + " and " + d.plots().size() + " plots in " + d.plotDir());
        }
        if (w.details().size() != 1) {
            stdout.println("wrote " + w.summary() + " (the summary of " + w.details().size() + " profiles)");
        }
    }

    /** @return the profiles to run: --profiles, else --profile, else the main job's (attentive, thesis, spec, thesis-code) */
    List<Profile> profiles() {
        if (profiles != null && options.profile != null) {
            throw new InputException("--profile " + options.profile.label() + " and --profiles: give one of them");
        }
        if (profiles != null && !profiles.isEmpty()) {
            return List.copyOf(new LinkedHashSet<>(profiles));
        }
        return options.profile != null ? List.of(options.profile) : Profile.MAIN_JOB;
    }

    /** @return where the runs of {@code p} go: {@code OUT/<label>} */
    static Path profileDir(Path root, Profile p) {
        // an --out that already names the profile's folder is that folder, not its parent
        Path name = root.getFileName();
        return name != null && name.toString().equals(p.label()) ? root : root.resolve(p.label());
    }

    /** @return this command as typed, for the report's header */
    private String commandLine() {
        return command("reproduce", spec.commandLine().getParseResult().originalArgs());
    }

    /** @return {@code scripts/conaim NAME ARGS...}, each argument quoted for a POSIX shell */
    static String command(String name, List<String> args) {
        StringBuilder sb = new StringBuilder("scripts/conaim");
        List<String> a = new ArrayList<>(args);
        if (!a.isEmpty() && a.get(0).equals(name)) {
            a.remove(0);
        }
        sb.append(' ').append(name);
        for (String x : a) {
            sb.append(' ').append(Shell.quote(x));
        }
        return sb.toString();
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
        return quick && options.episodes == null && options.config == null ? " --episodes " + p.episodes() : "";
    }

    private List<Configuration> configurations() {
        if (only == null || only.isEmpty()) {
            return Configuration.all();
        }
        Set<Experiment> wanted = new LinkedHashSet<>();
        for (String s : only) {
            wanted.add(Experiment.parse(s));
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
