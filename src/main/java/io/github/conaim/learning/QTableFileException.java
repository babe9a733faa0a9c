package io.github.conaim.learning;

import java.io.IOException;
import java.nio.file.Path;

/** A Q-table file that cannot be used: missing, corrupt, truncated, of another version or size. */
public class QTableFileException extends IOException {

    private static final long serialVersionUID = 1L;

    private final transient Path file;
    private final String problem;

    /**
     * @param file    the file
     * @param problem what is wrong with it, in words
     */
    public QTableFileException(Path file, String problem) {
        super("Q-table file " + file + ": " + problem);
        this.file = file;
        this.problem = problem;
    }

    /**
     * @param file    the file
     * @param problem what is wrong with it
     * @param cause   the underlying error
     */
    public QTableFileException(Path file, String problem, Throwable cause) {
        super("Q-table file " + file + ": " + problem, cause);
        this.file = file;
        this.problem = problem;
    }

    /** @return the file */
    public Path getFile() {
        return file;
    }

    /** @return what is wrong with the file, without the file name */
    public String getProblem() {
        return problem;
    }
}
