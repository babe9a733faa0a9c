package io.github.conaim.app.cli;

import io.github.conaim.app.report.Plotting;
import io.github.conaim.app.report.StateInformationReport;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.study.StateInformation;
import io.github.conaim.experiment.study.StateProbe;
import io.github.conaim.learning.StateMode;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code conaim probe-state}: how much each state encoder tells about an imminent collision. */
@Command(name = "probe-state",
        header = "Measure how much each state encoder tells about an imminent collision.", mixinStandardHelpOptions = true,
        description = {
            "Drive an attentive agent's body with a behaviour policy, record every cycle's sonar, salience map and"
                + " winner, and score each state encoder (the thesis's and those beyond it) on held-out episodes:"
                + " the ROC area and the share of entropy explained for 'a collision within k actions', the states"
                + " visited and the share of held-out steps in unseen states. Prints a table; --report writes the"
                + " markdown report and its figure.",
            "Example: conaim probe-state --seeds 3 --update-docs"})
final class ProbeStateCommand implements Callable<Integer> {

    /** Where --update-docs writes. */
    static final Path DOC = Path.of("docs/state-information.md");

    @Spec
    CommandSpec spec;

    @Option(names = "--experiment", paramLabel = "EXP", defaultValue = "EXP02",
            description = "An attentive experiment whose actions, scene and agent are used (default ${DEFAULT-VALUE}).")
    String experiment;

    @Option(names = "--definition", paramLabel = "FILE",
            description = "A JSON file defining an attentive experiment of one's own, which --experiment may name"
                    + " (repeatable).")
    java.util.List<java.nio.file.Path> definitions = new java.util.ArrayList<>();

    @picocli.CommandLine.ParentCommand
    ConaimCli parent;

    @Option(names = "--policy", paramLabel = "POLICY", defaultValue = "STICKY",
            description = "The behaviour policy: ${COMPLETION-CANDIDATES} (default ${DEFAULT-VALUE}: CST's sticky"
                    + " random choice, runs of about 20 cycles).")
    StateProbe.Policy policy;

    @Option(names = "--profile", paramLabel = "PROFILE", converter = RunOptions.ProfileConverter.class,
            description = "The parameters (wheels, rotations, levels, action limit): ${COMPLETION-CANDIDATES} (any case,"
                    + " '-' for '_'; default ${bundle:defaults.profile}, as every command; docs/state-information.md"
                    + " is made with --profile spec).")
    Profile profile;

    /** @return the profile given, or {@link Profile#DEFAULT} */
    Profile profile() {
        return profile != null ? profile : Profile.DEFAULT;
    }

    @Option(names = "--config", paramLabel = "FILE",
            description = "JSON parameters over the profile's (the fields of config.json; see docs/reproduction-howto.md),"
                    + " e.g. the attention settings of the group's code.")
    Path config;

    @Option(names = "--seeds", converter = Counts.Seeds.class, paramLabel = "N", defaultValue = "3", description = "How many seeds (default ${DEFAULT-VALUE}).")
    int seeds;

    @Option(names = "--first-seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED, description = "The first seed (default ${DEFAULT-VALUE}).")
    long firstSeed;

    @Option(names = "--episodes", converter = Counts.Episodes.class, paramLabel = "N", defaultValue = "300",
            description = "Training episodes per seed, which fit the model (default ${DEFAULT-VALUE}).")
    int episodes;

    @Option(names = "--held-out", converter = Counts.Probe.class, paramLabel = "N", defaultValue = "100",
            description = "Held-out episodes per seed, which score it (default ${DEFAULT-VALUE}).")
    int heldOut;

    @Option(names = "--horizon", converter = Counts.Probe.class, paramLabel = "K", defaultValue = "5",
            description = "The event: a collision within K actions (default ${DEFAULT-VALUE}).")
    int horizon;

    @Option(names = "--report", paramLabel = "FILE", description = "Write the markdown report here (its figure beside it).")
    Path report;

    @Option(names = "--update-docs", description = "Write the report to " + "docs/state-information.md.")
    boolean updateDocs;

    @Override
    public Integer call() {
        Experiment e;
        try {
            e = RunCommand.experiment(parent, definitions, experiment);
        } catch (IllegalArgumentException x) {
            throw new InputException("--experiment: " + x.getMessage());
        }
        if (!e.attentive()) {
            throw new InputException("--experiment: " + e + " has no attention pathway to probe; use EXP02, EXP03, EXP05,"
                    + " EXP06 or an attentive experiment of one's own");
        }
        range("--seeds", seeds, 1, 100);
        range("--episodes", episodes, 1, 100_000);
        range("--held-out", heldOut, 1, 100_000);
        range("--horizon", horizon, 1, 10_000);
        if (report != null && updateDocs) {
            throw new InputException("--report and --update-docs: give one of them");
        }
        Path md = updateDocs ? DOC : report;
        if (md != null) {
            if (!md.getFileName().toString().endsWith(".md")) {
                throw new InputException("--report: must name a markdown file ending in .md, got " + md);
            }
            Plotting.require();
            new PathGuard().outputFile(updateDocs ? "--update-docs" : "--report", md);
        }
        if (config != null) {
            new PathGuard().inputFile("--config", config);
        }
        ExperimentConfig params;
        try {
            params = config == null ? profile().config() : ExperimentConfig.load(config, profile().config());
        } catch (IllegalArgumentException x) {
            throw new InputException(x.getMessage());
        }
        Configuration c = new Configuration(e, StateMode.SALIENCE);
        StateProbe probe = new StateProbe(c, params, e.loadScene(), policy, horizon);
        List<Long> s = new ArrayList<>();
        for (int i = 0; i < seeds; i++) {
            s.add(firstSeed + i);
        }
        StateProbe.Report r = probe.run(s, episodes, heldOut);
        PrintWriter out = spec.commandLine().getOut();
        out.println(String.format(Locale.ROOT, "%-28s %8s %6s %8s %8s %7s", "encoder", "states", "AUC", "entropy",
                "visited", "unseen"));
        for (StateProbe.Row row : r.rows()) {
            out.println(String.format(Locale.ROOT, "%-28s %8d %6.3f %8.3f %8.0f %7.3f", row.probed().name(), row.states(),
                    mean(row, StateInformation.Result::auc), mean(row, StateInformation.Result::entropyShare),
                    mean(row, x -> x.distinctStates()), mean(row, StateInformation.Result::unseenShare)));
        }
        if (md != null) {
            String setting = String.format(Locale.ROOT, "%s's agent and actions in the %s scene, profile `%s`%s, policy %s,"
                    + " %d training and %d held-out episodes per seed, seeds %d–%d, event: a collision within %d actions.",
                    e, e.scene(), profile().label(), config == null ? "" : " with `" + config.getFileName() + "`", policy,
                    episodes, heldOut, firstSeed, firstSeed + seeds - 1, horizon);
            List<Path> written = StateInformationReport.write(r, md, setting, command(md));
            for (Path p : written) {
                out.println("wrote " + p);
            }
        }
        out.flush();
        return ConaimCli.EXIT_OK;
    }

    private static double mean(StateProbe.Row r, java.util.function.ToDoubleFunction<StateInformation.Result> f) {
        return r.perSeed().stream().mapToDouble(f).average().orElse(Double.NaN);
    }

    private String command(Path md) {
        return "scripts/conaim probe-state --experiment " + experiment.toUpperCase(Locale.ROOT) + " --policy " + policy
                + " --profile " + profile().label() + (config == null ? "" : " --config " + Shell.quote(config.toString()))
                + " --seeds " + seeds + " --first-seed " + firstSeed + " --episodes "
                + episodes + " --held-out " + heldOut + " --horizon " + horizon
                + (updateDocs ? " --update-docs" : " --report " + md);
    }

    private static void range(String option, long v, long lo, long hi) {
        if (v < lo || v > hi) {
            throw new InputException(option + ": must be in [" + lo + ", " + hi + "], got " + v);
        }
    }
}
