package io.github.conaim.robot.replay;

/**
 * A line of a replayed sensor log that cannot be used: the message names the log, the 1-based
 * line number and what is wrong with which field and value.
 */
public class ReplayFormatException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final String source;
    private final long lineNumber;
    private final String problem;

    /**
     * @param source     the log's name, e.g. its path
     * @param lineNumber the 1-based line number
     * @param problem    what is wrong
     */
    public ReplayFormatException(String source, long lineNumber, String problem) {
        super(source + " line " + lineNumber + ": " + problem);
        this.source = source;
        this.lineNumber = lineNumber;
        this.problem = problem;
    }

    /** @return the log's name */
    public String getSource() {
        return source;
    }

    /** @return the 1-based number of the bad line */
    public long getLineNumber() {
        return lineNumber;
    }

    /** @return what is wrong, without the source and line */
    public String getProblem() {
        return problem;
    }
}
