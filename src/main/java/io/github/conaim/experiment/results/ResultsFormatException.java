package io.github.conaim.experiment.results;

import java.nio.file.Path;

/**
 * A stored run that cannot be read: a file is missing, malformed, or disagrees with the others.
 * The message names the file and what is wrong. It is an {@link IllegalArgumentException} because
 * it is bad input to whoever reads the results (the command line exits with code 2).
 */
public class ResultsFormatException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final transient Path file;

    /**
     * @param file    the file (or folder) at fault
     * @param problem what is wrong with it
     */
    public ResultsFormatException(Path file, String problem) {
        super(file + ": " + problem);
        this.file = file;
    }

    /**
     * @param file    the file (or folder) at fault
     * @param problem what is wrong with it
     * @param cause   the underlying error
     */
    public ResultsFormatException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
        this.file = file;
    }

    /** @return the file (or folder) at fault */
    public Path getFile() {
        return file;
    }
}
