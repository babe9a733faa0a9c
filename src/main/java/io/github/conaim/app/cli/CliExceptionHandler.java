package io.github.conaim.app.cli;

import java.io.PrintWriter;
import picocli.CommandLine;
import picocli.CommandLine.IExecutionExceptionHandler;
import picocli.CommandLine.IParameterExceptionHandler;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.TypeConversionException;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ParseResult;

/**
 * Turns exceptions escaping a subcommand into one line on stderr and an exit code:
 * {@link InputException} and {@link IllegalArgumentException} mean bad input (2), the rest failure (1).
 * The stack trace is logged at debug level only, so users never see one.
 */
final class CliExceptionHandler implements IExecutionExceptionHandler {

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(CliExceptionHandler.class);

    @Override
    public int handleExecutionException(Exception ex, CommandLine cl, ParseResult parseResult) {
        LOG.debug("command failed", ex);
        boolean badInput = ex instanceof InputException || ex instanceof IllegalArgumentException;
        String message = ex.getMessage() == null ? ex.getClass().getSimpleName() : ex.getMessage();
        cl.getErr().println("conaim: " + (badInput ? "" : "error: ") + message);
        cl.getErr().flush();
        return badInput ? ConaimCli.EXIT_BAD_INPUT : ConaimCli.EXIT_FAILURE;
    }

    /**
     * Bad arguments (an unknown option, a missing or unconvertible value): one line naming the
     * option and the value, and where to find the usage; exit 2.
     */
    static final class BadArguments implements IParameterExceptionHandler {
        @Override
        public int handleParseException(ParameterException ex, String[] args) {
            CommandLine cl = ex.getCommandLine();
            PrintWriter err = cl.getErr();
            err.println("conaim: " + message(ex, cl));
            err.flush();
            return ConaimCli.EXIT_BAD_INPUT;
        }
    }

    /**
     * @return {@code --option: why, got 'value'} for a value that does not convert, as the
     *         commands' own checks word it; otherwise picocli's message and where the usage is
     */
    static String message(ParameterException ex, CommandLine cl) {
        if (ex.getCause() instanceof TypeConversionException why && ex.getArgSpec() != null) {
            String name = ex.getArgSpec() instanceof OptionSpec o ? o.longestName() : ex.getArgSpec().paramLabel();
            return name + ": " + why.getMessage();
        }
        return ex.getMessage() + " (see '" + cl.getCommandSpec().qualifiedName() + " --help')";
    }

    /** A deprecated option name still works, with one line on stderr naming its replacement. */
    static void deprecated(CommandLine cl, String old, String replacement) {
        cl.getErr().println("conaim: warning: " + old + " is deprecated; use " + replacement);
        cl.getErr().flush();
    }
}
