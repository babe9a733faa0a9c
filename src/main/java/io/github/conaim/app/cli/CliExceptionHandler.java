package io.github.conaim.app.cli;

import io.github.conaim.app.report.Plotting;
import io.github.conaim.core.io.JsonMessages;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.CharacterCodingException;
import java.nio.file.AccessDeniedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import picocli.CommandLine;
import picocli.CommandLine.IExecutionExceptionHandler;
import picocli.CommandLine.IParameterExceptionHandler;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.TypeConversionException;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ParseResult;

/**
 * The one mapping from an exception escaping a subcommand to an exit code and one line on stderr
 * ({@link #exitCode}): bad input or arguments (2) are {@link InputException},
 * {@link IllegalArgumentException} (scene, configuration, results and replay errors among them),
 * a file that is not text, a path the file system refuses (missing, not a folder, read-only,
 * already there), and a report asked for without XChart on the class path
 * ({@link Plotting.UnavailableException}) or the CoppeliaSim body without JeroMQ; the rest is a failure (1). The message is cleaned of Jackson's source noise and
 * kept to one line. The stack trace is logged at debug level only, so users never see one.
 */
final class CliExceptionHandler implements IExecutionExceptionHandler {

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(CliExceptionHandler.class);
    /** The reasons a file system gives for a path the user gave that cannot be: bad input, not a failure. */
    private static final java.util.regex.Pattern BAD_PATH = java.util.regex.Pattern.compile("(?i)file name too long"
            + "|too many levels of symbolic links|read-only file system|operation not permitted|not a directory"
            + "|is a directory|no such device");

    @Override
    public int handleExecutionException(Exception ex, CommandLine cl, ParseResult parseResult) {
        LOG.debug("command failed", ex);
        int code = exitCode(ex);
        boolean badInput = code == ConaimCli.EXIT_BAD_INPUT;
        cl.getErr().println("conaim: " + (badInput ? "" : "error: ") + message(ex));
        cl.getErr().flush();
        return code;
    }

    /** @return {@link ConaimCli#EXIT_BAD_INPUT} for bad input or arguments, else {@link ConaimCli#EXIT_FAILURE} */
    static int exitCode(Throwable ex) {
        Throwable t = ex instanceof UncheckedIOException u && u.getCause() != null ? u.getCause() : ex;
        boolean badInput = ex instanceof InputException || ex instanceof IllegalArgumentException
                || ex instanceof Plotting.UnavailableException
                || ex instanceof io.github.conaim.coppelia.CoppeliaLibraries.UnavailableException
                || t instanceof CharacterCodingException || t instanceof NoSuchFileException
                || t instanceof NotDirectoryException || t instanceof AccessDeniedException
                || t instanceof FileAlreadyExistsException || t instanceof DirectoryNotEmptyException
                || t instanceof java.nio.file.ReadOnlyFileSystemException
                || t instanceof io.github.conaim.core.io.InputFiles.RefusedException
                || t instanceof FileSystemException f && f.getReason() != null && BAD_PATH.matcher(f.getReason()).find();
        return badInput ? ConaimCli.EXIT_BAD_INPUT : ConaimCli.EXIT_FAILURE;
    }

    /** @return the exception's message for people: one line, without Jackson's noise; its kind when it has none */
    static String message(Throwable ex) {
        String m = ex.getMessage();
        if (ex instanceof FileSystemException f && f.getReason() == null) {
            m = f.getFile() + ": " + kind(f);
        } else if (ex instanceof UncheckedIOException u && u.getCause() instanceof FileSystemException f
                && (m == null || m.isBlank() || m.equals(f.getMessage()) || m.endsWith(": " + f.getMessage()))) {
            String head = m == null || m.equals(f.getMessage()) ? "" : m.substring(0, m.length() - f.getMessage().length());
            m = head + f.getFile() + ": " + (f.getReason() != null ? f.getReason() : kind(f));
        }
        if (m == null || m.isBlank()) {
            m = ex.getClass().getSimpleName().replaceAll("([a-z])([A-Z])", "$1 $2").toLowerCase(java.util.Locale.ROOT);
        }
        return JsonMessages.clean(m);
    }

    private static String kind(FileSystemException f) {
        if (f instanceof NoSuchFileException) {
            return "no such file or folder";
        }
        if (f instanceof NotDirectoryException) {
            return "not a folder";
        }
        if (f instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (f instanceof FileAlreadyExistsException) {
            return "already exists (and is not what was expected: a file where a folder goes, or the other way round)";
        }
        if (f instanceof DirectoryNotEmptyException) {
            return "folder not empty";
        }
        return "file system error";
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
