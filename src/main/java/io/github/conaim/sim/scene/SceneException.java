package io.github.conaim.sim.scene;

/**
 * A scene file that cannot be used, with where and why: the file, the JSON path of the offending
 * value (e.g. {@code $.obstacles[2].size[0]}) and the problem. It is an
 * {@link IllegalArgumentException}, so the command line reports it as bad input (exit code 2).
 */
public final class SceneException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final String source;
    private final String path;
    private final String problem;

    /**
     * @param source  the file (or classpath resource) the scene came from
     * @param path    the JSON path of the offending value, {@code $} for the whole document
     * @param problem what is wrong, with the offending value
     */
    public SceneException(String source, String path, String problem) {
        super(source + ": " + path + ": " + problem);
        this.source = source;
        this.path = path;
        this.problem = problem;
    }

    /**
     * A problem with the file as a whole (missing, unreadable, a directory): the message names the
     * file and the problem, with no JSON path.
     *
     * @param source  the file (or classpath resource), or the name asked for
     * @param problem what is wrong
     */
    public SceneException(String source, String problem) {
        super(source + ": " + problem);
        this.source = source;
        this.path = "$";
        this.problem = problem;
    }

    /** @return the file or resource the scene came from */
    public String source() {
        return source;
    }

    /** @return the JSON path of the offending value */
    public String path() {
        return path;
    }

    /** @return what is wrong */
    public String problem() {
        return problem;
    }
}
