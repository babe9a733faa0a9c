package io.github.conaim.app.cli;

import picocli.CommandLine;
import picocli.CommandLine.IExecutionExceptionHandler;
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
}
