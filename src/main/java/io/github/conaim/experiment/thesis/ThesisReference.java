package io.github.conaim.experiment.thesis;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/**
 * The thesis's own test-phase figures (§7.5, SPEC §7): the mean count, over the three greedy test
 * runs, of the rotate action of each attentive configuration, and of the turns of the
 * non-attentive agent of the same scene.
 */
public final class ThesisReference {

    /** Column of the thesis table for a non-attentive agent. */
    public static final String NON_ATTENTIVE = "NON_ATTENTIVE";

    private static final Map<String, Double> COUNTS = new LinkedHashMap<>();

    static {
        put("EXP02", "SALIENCE", 1692.66);
        put("EXP02", "SONAR", 692.66);
        put("EXP02", "SALIENCE_SONAR", 365);
        put("EXP01", NON_ATTENTIVE, 261.66);
        put("EXP05", "SALIENCE", 590);
        put("EXP05", "SONAR", 320);
        put("EXP05", "SALIENCE_SONAR", 242.3);
        put("EXP04", NON_ATTENTIVE, 125.6);
        put("EXP03", "SALIENCE", 271.66);
        put("EXP03", "SONAR", 238);
        put("EXP03", "SALIENCE_SONAR", 226);
        put("EXP06", "SALIENCE", 257);
        put("EXP06", "SONAR", 222.6);
        put("EXP06", "SALIENCE_SONAR", 122.3);
    }

    private ThesisReference() {
    }

    private static void put(String experiment, String column, double value) {
        COUNTS.put(experiment + "/" + column, value);
    }

    /**
     * @param experiment e.g. {@code "EXP02"}
     * @param column     a state mode name, or {@link #NON_ATTENTIVE} with EXP01/EXP04
     * @return the thesis's mean test count of the rotate (or turn) action, if it reports one
     */
    public static Optional<Double> testActionCount(String experiment, String column) {
        return Optional.ofNullable(COUNTS.get(experiment + "/" + column));
    }
}
