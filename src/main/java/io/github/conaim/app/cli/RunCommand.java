package io.github.conaim.app.cli;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.study.Job;
import io.github.conaim.experiment.study.Reproduction;
import io.github.conaim.experiment.results.RunResult;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** Trains and tests one configuration with one seed. */
@Command(name = "run",
        header = "Train and test one configuration with one seed.", mixinStandardHelpOptions = true,
        description = {"Train and test one configuration with one seed; results go to OUT/<EXP-mode>/seed-<n>/.",
            "Example: conaim run EXP02 --mode salience --seed 1 --out results"})
final class RunCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "EXPERIMENT", completionCandidates = Candidates.Experiments.class,
            description = "${COMPLETION-CANDIDATES}, an experiment a --definition file defines, or a definition"
                    + " file (FILE.json) itself.")
    String experiment;

    @Option(names = "--definition", paramLabel = "FILE",
            description = "A JSON file defining an experiment of one's own (repeatable); see"
                    + " docs/reproduction-howto.md.")
    List<Path> definitions = new ArrayList<>();

    @ParentCommand
    ConaimCli parent;

    @Option(names = "--mode", paramLabel = "MODE", completionCandidates = Candidates.Modes.class,
            description = "State mode: ${COMPLETION-CANDIDATES} (default the profile's: under the default profile"
                    + " task, focus for an attentive experiment and sonar-nearest for EXP01 and EXP04, study 4's picks;"
                    + " under the others the experiment's first, sonar for EXP01 and EXP04, salience for the others).")
    String mode;

    @Option(names = "--seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED, description = "Seed (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "results",
            description = "Results root (default ${DEFAULT-VALUE}).")
    Path out;

    @Mixin
    RunOptions options;

    @Mixin
    BodyOptions body;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        Experiment id = experiment(parent, definitions, experiment);
        Configuration c = new Configuration(id, mode == null ? options.profile().defaultMode(id)
                : Configuration.parseMode(id, mode));
        if (seed < 0) {
            throw new IllegalArgumentException("--seed must not be negative, got " + seed);
        }
        if (seed > Job.MAX_SEED) {
            throw new IllegalArgumentException("--seed must be at most " + Job.MAX_SEED
                    + " (18 digits, as result folders are named), got " + seed);
        }
        body.check();
        ExperimentConfig p = options.parameters(c, null);
        options.guard().outputFolder("--out", out);
        Job job = new Job(c, seed);
        PrintWriter stdout = spec.commandLine().getOut();
        RunResult r;
        try (ProgressReporter bar = new ProgressReporter(job.toString(), List.of(job), p.episodes(), p.testRuns(),
                !options.noProgress, System.err)) {
            Reproduction reproduction = new Reproduction(p, out, options.resume);
            try (BodyOptions.Opened opened = body.apply(reproduction)) {
                r = reproduction.runJob(job, bar);
            } catch (io.github.conaim.coppelia.CoppeliaException.Lost e) {
                throw BodyOptions.lost(e);
            }
        }
        if (r == null) {
            java.util.Optional<String> legacy = io.github.conaim.experiment.results.StoredIdentity.requireSame(
                    job.dir(out), c, seed, p, null).legacy();
            stdout.println(Words.skipped(job.toString(), job.dir(out)) + legacy.map(l -> " (" + l.substring(
                    l.indexOf(": ") + 2) + ")").orElse(""));
        } else {
            stdout.println(summary(r));
            stdout.println("wrote " + job.dir(out));
        }
        stdout.flush();
        return ConaimCli.EXIT_OK;
    }

    /**
     * @param parent      the command line, whose catalogue is searched, or null (the thesis's)
     * @param definitions definition files to add to it
     * @param name        an experiment's name, or a definition file ending in {@code .json}
     * @return the experiment
     * @throws IllegalArgumentException naming the file, field and value, or the known experiments
     */
    static Experiment experiment(ConaimCli parent, List<Path> definitions, String name) {
        io.github.conaim.experiment.Experiments catalogue = parent == null
                ? io.github.conaim.experiment.Experiments.thesis() : parent.experiments;
        List<Path> files = new ArrayList<>(definitions);
        if (name.endsWith(".json")) {
            files.add(Path.of(name));
        }
        for (Path d : files) {
            catalogue = catalogue.withDefinition(d);
            if (d.toString().equals(name)) {
                name = catalogue.all().get(catalogue.all().size() - 1).name();
            }
        }
        return catalogue.parse(name);
    }

    /** One line: cycles, time, speed and the mean test count of each action. */
    static String summary(RunResult r) {
        StringBuilder sb = new StringBuilder();
        sb.append(r.configuration().slug()).append(" seed ").append(r.seed()).append(": ").append(r.totalCycles())
                .append(" cycles in ").append(String.format("%.1f s", r.wallSeconds())).append(" (")
                .append(String.format("%.0f", r.cyclesRun() / Math.max(1e-9, r.wallSeconds())))
                .append(" cycles/s").append(r.cyclesRun() != r.totalCycles() ? " over the " + r.cyclesRun()
                        + " cycles run since the resume" : "").append("); test action counts (mean of ").append(Words.count(r.test().size(), "test run")).append("):");
        for (int a = 0; a < r.actionNames().size(); a++) {
            double s = 0;
            for (EpisodeMetrics m : r.test()) {
                s += m.actionCount(a);
            }
            sb.append(' ').append(r.actionNames().get(a)).append('=')
                    .append(String.format("%.2f", r.test().isEmpty() ? 0 : s / r.test().size()));
        }
        return sb.toString();
    }
}
