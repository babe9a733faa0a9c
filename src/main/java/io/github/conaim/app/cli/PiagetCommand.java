package io.github.conaim.app.cli;

import io.github.conaim.experiment.thesis.ThesisDeployments;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.piaget.PiagetExperiment;
import io.github.conaim.experiment.piaget.PiagetParameters;
import io.github.conaim.app.report.PiagetReport;
import io.github.conaim.experiment.piaget.PiagetResults;
import io.github.conaim.experiment.piaget.PiagetRun;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** The Piagetian experiments beyond the thesis: run them, and write their report. */
@Command(name = "piaget", mixinStandardHelpOptions = true,
        description = {"Piagetian experiments beyond the thesis: TOUCH and SOUND (Table 5.2 substages 1-2),"
            + " TRACK (Table 5.1 substages 1-3).",
            "Example: conaim piaget run TRACK --seeds 3 --out results/piaget && conaim piaget report results/piaget"},
        subcommands = {PiagetCommand.Run.class, PiagetCommand.Report.class})
final class PiagetCommand implements Callable<Integer> {

    /** The report's name in the results folder unless --report or --update-docs says otherwise. */
    static final String REPORT_NAME = "reproduction-piaget.md";

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        return ConaimCli.usageError(spec);
    }

    /** {@code TOUCH, SOUND, TRACK, ALL}. */
    static final class Experiments implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() {
            List<String> names = new java.util.ArrayList<>();
            for (PiagetExperiment e : PiagetExperiment.thesis()) {
                names.add(e.name());
            }
            names.add("ALL");
            return names.iterator();
        }
    }

    /** Runs one experiment's conditions for several seeds. */
    @Command(name = "run", mixinStandardHelpOptions = true,
            description = {"Run TOUCH, SOUND or TRACK (or ALL): every condition, random, reflex and learned agents, for"
                + " each seed; results go to OUT/<EXPERIMENT>/<condition>-seed-<n>.json. A result that is already"
                + " there, made with the same parameters, is kept and its run skipped (one line says so); --force"
                + " runs everything again.",
                "Example: conaim piaget run TOUCH --quick"})
    static final class Run implements Callable<Integer> {

        /** Where results go by default; --quick runs go under results/quick/. */
        static final String DEFAULT_OUT = "results/piaget";
        /** Where --quick results go by default. */
        static final String QUICK_OUT = "results/quick/piaget";

        @Parameters(index = "0", paramLabel = "EXPERIMENT", completionCandidates = Experiments.class,
                description = "${COMPLETION-CANDIDATES}.")
        String experiment;

        @Option(names = "--seeds", converter = Counts.Seeds.class, paramLabel = "N", defaultValue = "3",
                description = "Seeds per condition (default ${DEFAULT-VALUE}), from --first-seed on.")
        int seeds;

        @Option(names = "--first-seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED,
                description = "The first seed (default ${DEFAULT-VALUE}).")
        long firstSeed;

        @Option(names = "--episodes", paramLabel = "N", description = "Training episodes (default: TOUCH/SOUND 1000, TRACK 500; --quick 60/30).")
        Integer episodes;

        @Option(names = "--test-runs", paramLabel = "N", description = "Test runs (default 20; --quick 5).")
        Integer testRuns;

        @Option(names = "--test-episodes", hidden = true, paramLabel = "N", description = "Deprecated: --test-runs N.")
        Integer legacyTestEpisodes;

        @Option(names = "--quick", description = "Reduced scale, for a first look; results go to " + QUICK_OUT
                + " unless --out says otherwise.")
        boolean quick;

        @Option(names = "--out", paramLabel = "DIR",
                description = "Results folder (default " + DEFAULT_OUT + "; with --quick " + QUICK_OUT + ").")
        Path out;

        @Option(names = "--jobs", converter = Counts.Jobs.class, paramLabel = "N", description = "Runs in parallel (default: the number of cores).")
        Integer jobs;

        @Option(names = "--no-progress", description = "No progress lines on stderr.")
        boolean noProgress;

        @Option(names = "--resume", description = "Keep the results already in OUT and run only the missing ones (the"
                + " default, as run and reproduce do).")
        boolean resume;

        @Option(names = "--force", description = "Run everything again, overwriting the results already in OUT.")
        boolean force;

        @Spec
        CommandSpec spec;

        /** One run to make. */
        private record Task(PiagetExperiment experiment, PiagetExperiment.Condition condition, PiagetParameters p,
                long seed, Path file) {
        }

        @Override
        public Integer call() throws Exception {
            checkOptions();
            int threads = jobs != null ? jobs : Runtime.getRuntime().availableProcessors();
            if (threads <= 0) {
                throw new InputException("--jobs must be positive, got " + threads);
            }
            Path dir = out != null ? out : Path.of(quick ? QUICK_OUT : DEFAULT_OUT);
            new PathGuard().outputFolder("--out", dir);
            List<PiagetExperiment> which = experiment.trim().equalsIgnoreCase("ALL")
                    ? PiagetExperiment.thesis() : List.of(PiagetExperiment.parse(experiment));
            List<Task> tasks = new ArrayList<>();
            int kept = 0;
            java.util.Map<Path, PiagetRun.Output> stored = null;
            for (PiagetExperiment e : which) {
                PiagetParameters p = e.defaults(quick);
                p = p.withEpisodes(episodes == null ? p.trainEpisodes() : episodes,
                        testRuns == null ? p.testEpisodes() : testRuns);
                for (PiagetExperiment.Condition c : e.conditions()) {
                    for (long seed = firstSeed; seed < firstSeed + seeds; seed++) {
                        Path f = PiagetResults.file(dir, e, c.id(), seed);
                        if (Files.exists(f) && !force) {
                            if (stored == null) {
                                stored = stored(dir);
                            }
                            PiagetRun.Output o = stored.get(f);
                            if (o == null || !sameParameters(o.params(), p)) {
                                throw new InputException(f + ": holds a result made with other parameters"
                                        + (o == null ? "" : " (" + describe(o.params()) + ", not " + describe(p) + ")")
                                        + "; give --force to overwrite it, or another --out");
                            }
                            kept++;
                            continue;
                        }
                        tasks.add(new Task(e, c, p, seed, f));
                    }
                }
            }
            PrintWriter stdout = spec.commandLine().getOut();
            PrintWriter stderr = spec.commandLine().getErr();
            ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, Math.max(1, tasks.size())));
            long t0 = System.nanoTime();
            try {
                List<Future<PiagetRun.Output>> running = new ArrayList<>();
                for (Task t : tasks) {
                    running.add(pool.submit(() -> new PiagetRun(t.experiment(), t.condition(), t.p(), t.seed()).run()));
                }
                // written and printed in a fixed order, whatever order the runs finish in
                for (int i = 0; i < tasks.size(); i++) {
                    Task t = tasks.get(i);
                    PiagetRun.Output o = running.get(i).get();
                    Path f = PiagetResults.write(dir, o);
                    stdout.println(String.format(Locale.ROOT, "%s %s seed %d: random %s, reflex %s, learned %s"
                            + " (%d cycles) -> %s", t.experiment(), t.condition().id(), t.seed(), v(t.experiment(),
                            o.random()), v(t.experiment(), o.reflex()), v(t.experiment(), o.learned()), o.cycles(), f));
                    stdout.flush();
                    if (!noProgress) {
                        double el = (System.nanoTime() - t0) / 1e9;
                        stderr.println(String.format(Locale.ROOT, "piaget run: %d/%d runs in %s", i + 1, tasks.size(),
                                ProgressReporter.duration(el)));
                        stderr.flush();
                    }
                }
            } catch (java.util.concurrent.ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof RuntimeException r) {
                    throw r;
                }
                throw e;
            } finally {
                pool.shutdownNow();
            }
            if (kept > 0) {
                stdout.println(Words.skipped(Words.count(kept, "run"), dir));
            }
            if (!tasks.isEmpty()) {
                stdout.println("wrote " + dir + " (" + Words.count(tasks.size(), "run") + ")");
            }
            stdout.flush();
            return ConaimCli.EXIT_OK;
        }

        /** @return the results stored under {@code dir}, by the file each is in */
        private static java.util.Map<Path, PiagetRun.Output> stored(Path dir) {
            java.util.Map<Path, PiagetRun.Output> byFile = new java.util.HashMap<>();
            try {
                for (PiagetRun.Output o : PiagetResults.readAll(dir)) {
                    byFile.put(PiagetResults.file(dir, o.experiment(), o.condition(), o.seed()), o);
                }
            } catch (IllegalArgumentException e) {
                throw new InputException(e.getMessage());
            }
            return byFile;
        }

        /** @return whether two runs' stored parameters (those a result file records) are the same */
        private static boolean sameParameters(PiagetParameters a, PiagetParameters b) {
            return a.trainEpisodes() == b.trainEpisodes() && a.testEpisodes() == b.testEpisodes()
                    && a.episodeCycles() == b.episodeCycles() && a.cyclePeriodMs() == b.cyclePeriodMs();
        }

        private static String describe(PiagetParameters p) {
            return p.trainEpisodes() + " training and " + p.testEpisodes() + " test episodes of " + p.episodeCycles()
                    + " cycles";
        }

        /** Refuses options that contradict each other or are out of range (the deprecated one taken over). */
        private void checkOptions() {
            if (legacyTestEpisodes != null) {
                CliExceptionHandler.deprecated(spec.commandLine(), "--test-episodes N", "--test-runs N");
                if (testRuns != null) {
                    throw new InputException("give --test-runs N or the deprecated --test-episodes N, not both");
                }
                testRuns = legacyTestEpisodes;
            }
            if (seeds < 1) {
                throw new InputException("--seeds must be at least 1, got " + seeds);
            }
            if ((episodes != null && episodes < 1) || (testRuns != null && testRuns < 1)) {
                throw new InputException("--episodes and --test-runs must be at least 1");
            }
            if (resume && force) {
                throw new InputException("--resume and --force: give one of them");
            }
        }

        private static String v(PiagetExperiment e, double x) {
            return e.headingError() ? String.format(Locale.ROOT, "%.1f°", x) : String.format(Locale.ROOT, "%.3f in view", x);
        }
    }

    /** Writes the report from the stored runs. */
    @Command(name = "report", mixinStandardHelpOptions = true,
            description = {"Write the Piagetian report (markdown, atomically) from the runs in DIR: by default to"
                + " DIR/" + REPORT_NAME + "; --update-docs refreshes the committed " + PiagetReport.DOC_PATH + ".",
                "Example: conaim piaget report results/piaget --update-docs"})
    static final class Report implements Callable<Integer> {

        @Parameters(index = "0", arity = "0..1", paramLabel = "DIR", defaultValue = "results/piaget",
                description = "Results folder (default ${DEFAULT-VALUE}).")
        Path results;

        @Option(names = "--report", paramLabel = "FILE",
                description = "The report to write (default DIR/" + REPORT_NAME + ").")
        Path report;

        @Option(names = "--update-docs", description = "Write the committed " + PiagetReport.DOC_PATH + " instead.")
        boolean updateDocs;

        @Option(names = "--results", hidden = true, paramLabel = "DIR", description = "Deprecated: the positional DIR.")
        Path legacyResults;

        @Option(names = "--output", hidden = true, paramLabel = "FILE", description = "Deprecated: --report FILE.")
        Path legacyOutput;

        @Spec
        CommandSpec spec;

        @Override
        public Integer call() {
            if (legacyResults != null) {
                CliExceptionHandler.deprecated(spec.commandLine(), "--results DIR", "the positional DIR");
                results = legacyResults;
            }
            if (legacyOutput != null) {
                CliExceptionHandler.deprecated(spec.commandLine(), "--output FILE", "--report FILE");
                if (report != null) {
                    throw new InputException("give --report FILE or the deprecated --output FILE, not both");
                }
                report = legacyOutput;
            }
            if (report != null && updateDocs) {
                throw new InputException("--report " + report + " and --update-docs: give one of them");
            }
            Path output = report != null ? report : updateDocs ? Path.of(PiagetReport.DOC_PATH)
                    : results.resolve(REPORT_NAME);
            if (Files.isDirectory(results)) {
                new PathGuard().inputFolder("DIR", results, rel -> rel.toString().endsWith(".json"))
                        .outputFile(report != null ? "--report" : updateDocs ? "--update-docs" : "the default report",
                                output);
            }
            List<PiagetRun.Output> runs = PiagetResults.readAll(results);
            if (runs.isEmpty()) {
                throw new IllegalArgumentException(results + ": no Piagetian runs (run scripts/conaim piaget run first)");
            }
            AtomicFiles.writeString(output, PiagetReport.markdown(runs, results.toString(), ThesisDeployments.registry()));
            spec.commandLine().getOut().println("wrote " + output + " (from " + runs.size() + " runs in " + results + ")");
            return ConaimCli.EXIT_OK;
        }
    }
}
