package io.github.conaim.app.cli;

import io.github.conaim.experiment.ThesisDeployments;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.piaget.PiagetExperiment;
import io.github.conaim.experiment.piaget.PiagetParameters;
import io.github.conaim.app.report.PiagetReport;
import io.github.conaim.experiment.piaget.PiagetResults;
import io.github.conaim.experiment.piaget.PiagetRun;
import io.github.conaim.piaget.design.DesignRegistry;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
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
            for (PiagetExperiment e : PiagetExperiment.values()) {
                names.add(e.name());
            }
            names.add("ALL");
            return names.iterator();
        }
    }

    /** Runs one experiment's conditions for several seeds. */
    @Command(name = "run", mixinStandardHelpOptions = true,
            description = {"Run TOUCH, SOUND or TRACK (or ALL): every condition, random, reflex and learned agents, for"
                + " each seed; results go to OUT/<EXPERIMENT>/<condition>-seed-<n>.json.",
                "Example: conaim piaget run TOUCH --quick"})
    static final class Run implements Callable<Integer> {

        @Parameters(index = "0", paramLabel = "EXPERIMENT", completionCandidates = Experiments.class,
                description = "${COMPLETION-CANDIDATES}.")
        String experiment;

        @Option(names = "--seeds", paramLabel = "N", defaultValue = "3",
                description = "Seeds 1..N (default ${DEFAULT-VALUE}).")
        int seeds;

        @Option(names = "--episodes", paramLabel = "N", description = "Training episodes (default: TOUCH/SOUND 1000, TRACK 500; --quick 60/30).")
        Integer episodes;

        @Option(names = "--test-episodes", paramLabel = "N", description = "Test episodes (default 20; --quick 5).")
        Integer testEpisodes;

        @Option(names = "--quick", description = "Reduced scale, for a first look.")
        boolean quick;

        @Option(names = "--out", paramLabel = "DIR", defaultValue = "results/piaget",
                description = "Results folder (default ${DEFAULT-VALUE}).")
        Path out;

        @Spec
        CommandSpec spec;

        @Override
        public Integer call() {
            if (seeds < 1) {
                throw new IllegalArgumentException("--seeds must be at least 1, got " + seeds);
            }
            if ((episodes != null && episodes < 1) || (testEpisodes != null && testEpisodes < 1)) {
                throw new IllegalArgumentException("--episodes and --test-episodes must be at least 1");
            }
            new PathGuard().outputFolder("--out", out);
            List<PiagetExperiment> which = experiment.trim().equalsIgnoreCase("ALL")
                    ? List.of(PiagetExperiment.values()) : List.of(PiagetExperiment.parse(experiment));
            PrintWriter stdout = spec.commandLine().getOut();
            int written = 0;
            for (PiagetExperiment e : which) {
                PiagetParameters p = e.defaults(quick);
                p = p.withEpisodes(episodes == null ? p.trainEpisodes() : episodes,
                        testEpisodes == null ? p.testEpisodes() : testEpisodes);
                for (PiagetExperiment.Condition c : e.conditions()) {
                    for (long seed = 1; seed <= seeds; seed++) {
                        PiagetRun.Output o = new PiagetRun(e, c, p, seed).run();
                        Path f = PiagetResults.write(out, o);
                        stdout.println(String.format(Locale.ROOT, "%s %s seed %d: random %s, reflex %s, learned %s"
                                + " (%d cycles) -> %s", e, c.id(), seed, v(e, o.random()), v(e, o.reflex()),
                                v(e, o.learned()), o.cycles(), f));
                        stdout.flush();
                        written++;
                    }
                }
            }
            stdout.println("wrote " + out + " (" + Words.count(written, "run") + ")");
            stdout.flush();
            return ConaimCli.EXIT_OK;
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
