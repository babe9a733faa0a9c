package io.github.conaim.app.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The {@code conaim} command line. Each subcommand is its own class registered below; the
 * launcher {@code scripts/conaim} builds the project when needed and runs this class.
 *
 * <p>Exit codes: 0 done, 1 failure, 2 bad arguments or input.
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
        })
public final class ConaimCli implements Runnable {

    /** Exit code of a run that completed. */
    public static final int EXIT_OK = 0;
    /** Exit code of a run that failed for a reason other than its input. */
    public static final int EXIT_FAILURE = 1;
    /** Exit code for bad arguments or bad input files. */
    public static final int EXIT_BAD_INPUT = 2;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Builds the configured command line, shared by {@link #main} and the tests. */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new ConaimCli());
        cl.setExecutionExceptionHandler(new CliExceptionHandler());
        return cl;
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
        System.exit(commandLine().execute(args));
    }
}
