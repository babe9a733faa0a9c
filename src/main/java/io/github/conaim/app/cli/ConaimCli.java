package io.github.conaim.app.cli;

import java.io.PrintWriter;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;

/**
 * The {@code conaim} command line. Each subcommand is its own class registered below; the
 * launcher {@code scripts/conaim} builds the project when needed and runs this class.
 *
 * <p>One grammar for every command: {@code --out DIR} is always a folder, {@code --report FILE}
 * a report file, {@code --seed N} one seed and {@code --seeds N} a count of them; placeholders are
 * {@code N}, {@code DIR}, {@code FILE}; enumerated values are listed in {@code --help}. A command
 * that writes files says where, in one line {@code wrote PATH ...}, on stdout (on stderr when its
 * stdout carries data, as with {@code sense} and {@code design}). Exit codes, listed in every
 * {@code --help}: 0 done, 1 failure, 2 bad arguments or input (one line naming the option and the
 * value). {@code conaim} with no command prints its usage and exits 2.
 */
@Command(
        name = "conaim",
        mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = "CONAIM bottom-up attention and learning over the attentional space, on CST.",
        subcommands = {
            CommandLine.HelpCommand.class,
            RunCommand.class,
            ReproduceCommand.class,
            SweepCommand.class,
            DemoCommand.class,
            CatalogCommand.class,
            AttentionCommand.class,
            SenseCommand.class,
            BenchCommand.class,
            ViewCommand.class,
            DesignCommand.class,
            ReportCommand.class,
            ValidateCommand.class,
            PiagetCommand.class,
            ProbeStateCommand.class,
            CoppeliaCommand.class,
        })
public final class ConaimCli implements Callable<Integer> {

    /** Exit code of a run that completed. */
    public static final int EXIT_OK = 0;
    /** Exit code of a run that failed for a reason other than its input. */
    public static final int EXIT_FAILURE = 1;
    /** Exit code for bad arguments or bad input files. */
    public static final int EXIT_BAD_INPUT = 2;

    /** Width in pixels of every window and rendered frame unless {@code --width} says otherwise. */
    static final String DEFAULT_WIDTH = "900";
    /** The one default seed of every command that takes --seed or --first-seed. */
    static final String DEFAULT_SEED = "1";

    /** The exit codes every {@code --help} lists unless its command lists its own. */
    static final Map<String, String> EXIT_CODES = exitCodes("done", "failure", "bad arguments or input");

    @CommandLine.Spec
    CommandSpec spec;

    /** The experiments {@code run} and {@code sweep} know by name besides the definition files given them. */
    final io.github.conaim.experiment.Experiments experiments;

    private ConaimCli(io.github.conaim.experiment.Experiments experiments) {
        this.experiments = experiments;
    }

    @Override
    public Integer call() {
        return usageError(spec);
    }

    /** Prints the usage of a command that needs a subcommand to stderr; @return {@link #EXIT_BAD_INPUT} */
    static int usageError(CommandSpec spec) {
        PrintWriter err = spec.commandLine().getErr();
        spec.commandLine().usage(err);
        err.flush();
        return EXIT_BAD_INPUT;
    }

    /** @return the exit-code list of a {@code --help}: 0, 1 and 2 with these meanings */
    static Map<String, String> exitCodes(String ok, String failure, String badInput) {
        Map<String, String> m = new LinkedHashMap<>();
        m.put(Integer.toString(EXIT_OK), ok);
        m.put(Integer.toString(EXIT_FAILURE), failure);
        m.put(Integer.toString(EXIT_BAD_INPUT), badInput);
        return m;
    }

    /** Builds the configured command line, shared by {@link #main} and the tests. */
    public static CommandLine commandLine() {
        return commandLine(io.github.conaim.experiment.Experiments.thesis());
    }

    /**
     * Builds the command line with a catalogue of experiments, for a program of one's own that
     * runs experiments defined in Java through {@code run} and {@code sweep}:
     *
     * <pre>{@code
     * public static void main(String[] args) {
     *     System.exit(ConaimCli.commandLine(Experiments.thesis().with(myExperiment)).execute(args));
     * }
     * }</pre>
     *
     * @param catalogue the experiments known by name
     * @return the command line
     */
    public static CommandLine commandLine(io.github.conaim.experiment.Experiments catalogue) {
        CommandLine cl = new CommandLine(new ConaimCli(java.util.Objects.requireNonNull(catalogue, "catalogue")));
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setResourceBundle(new HelpValues()); // the defaults --help quotes, read from the constants
        cl.setExecutionStrategy(parsed -> {
            warnDeprecatedProfiles(parsed);
            return new CommandLine.RunLast().execute(parsed);
        });
        cl.setExecutionExceptionHandler(new CliExceptionHandler());
        cl.setParameterExceptionHandler(new CliExceptionHandler.BadArguments());
        listExitCodes(cl);
        return cl;
    }

    /**
     * Prints one {@code conaim: warning:} line per deprecated profile the command line names, on the
     * command's own error stream (where a test or a caller of {@link #commandLine} captures it).
     */
    static void warnDeprecatedProfiles(CommandLine.ParseResult parsed) {
        for (CommandLine.ParseResult r = parsed; r != null; r = r.hasSubcommand() ? r.subcommand() : null) {
            if (r.isUsageHelpRequested() || r.isVersionHelpRequested()) {
                return;
            }
        }
        java.util.Set<io.github.conaim.experiment.Profile> seen = new java.util.LinkedHashSet<>();
        for (CommandLine.ParseResult r = parsed; r != null; r = r.hasSubcommand() ? r.subcommand() : null) {
            for (CommandLine.Model.OptionSpec o : r.matchedOptions()) {
                Object v = o.getValue();
                for (Object x : v instanceof java.util.Collection<?> c ? c : java.util.List.of(v == null ? "" : v)) {
                    if (x instanceof io.github.conaim.experiment.Profile p && seen.add(p)) {
                        PrintWriter err = r.commandSpec().commandLine().getErr();
                        p.deprecation().ifPresent(line -> err.println("conaim: warning: " + line));
                        err.flush();
                    }
                }
            }
        }
    }

    private static void listExitCodes(CommandLine cl) {
        CommandSpec s = cl.getCommandSpec();
        if (s.usageMessage().exitCodeList().isEmpty()) {
            s.usageMessage().exitCodeListHeading("Exit codes:%n").exitCodeList(EXIT_CODES);
        }
        for (CommandLine sub : cl.getSubcommands().values()) {
            listExitCodes(sub);
        }
    }

    /**
     * Runs the command line with {@code args}.
     *
     * @param args the arguments
     */
    public static void main(String[] args) {
        // The CLI chooses the binding (slf4j-simple) and keeps it quiet unless asked otherwise.
        if (System.getProperty("org.slf4j.simpleLogger.defaultLogLevel") == null) {
            System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
        }
        Interruption.install(args, System.err);
        int code = commandLine().execute(args);
        Interruption.finished();
        System.exit(code);
    }
}
