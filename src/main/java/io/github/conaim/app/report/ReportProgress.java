package io.github.conaim.app.report;

/**
 * Told as a report draws its figures, so that a command can show how far it is; the report itself
 * never prints.
 */
@FunctionalInterface
public interface ReportProgress {

    /** Tells nothing. */
    ReportProgress NONE = (report, index, total, what) -> { };

    /**
     * @param report the report being written (a file name)
     * @param index  the configuration whose figures come next, from 0; {@code total} for the
     *               figures that compare configurations
     * @param total  the configurations with figures
     * @param what   what is drawn next, e.g. {@code EXP02-salience}
     */
    void drawing(String report, int index, int total, String what);
}
