package io.github.conaim.piaget;

import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import java.util.List;
import java.util.Objects;

/**
 * One activity row of Tables 5.1-5.11: the sensorimotor substage it belongs to, what is done, the
 * expected result, the comments column and the sensors that capture the data it needs.
 *
 * @param table          the thesis table, e.g. "5.1"
 * @param ability        the ability the table is about
 * @param substage       Piaget's sensorimotor substage, 1..6
 * @param activity       the Activity column
 * @param expectedResult the Expected result column
 * @param comments       the Comments column; may be empty or "-" where the thesis has no comment
 * @param sensors        the Sensors column split into sensors, at least one
 */
@JsonPropertyOrder({"table", "ability", "substage", "activity", "expectedResult", "comments", "sensors"})
public record CatalogEntry(String table, Ability ability, int substage, String activity,
        String expectedResult, String comments, List<String> sensors) {

    /** The first sensorimotor substage (reflexes, 0-1 month). */
    public static final int MIN_SUBSTAGE = 1;
    /** The last sensorimotor substage (18-24 months). */
    public static final int MAX_SUBSTAGE = 6;

    /**
     * Validates the row.
     *
     * @throws IllegalArgumentException if the substage is outside 1..6, a text column is blank
     *                                  (comments excepted) or there is no sensor
     */
    public CatalogEntry {
        Objects.requireNonNull(table, "table");
        Objects.requireNonNull(ability, "ability");
        Objects.requireNonNull(activity, "activity");
        Objects.requireNonNull(expectedResult, "expectedResult");
        Objects.requireNonNull(comments, "comments");
        Objects.requireNonNull(sensors, "sensors");
        if (table.isBlank()) {
            throw new IllegalArgumentException("table must not be blank");
        }
        checkSubstage(substage);
        if (activity.isBlank()) {
            throw new IllegalArgumentException("activity must not be blank");
        }
        if (expectedResult.isBlank()) {
            throw new IllegalArgumentException("expectedResult must not be blank");
        }
        sensors = List.copyOf(sensors);
        if (sensors.isEmpty()) {
            throw new IllegalArgumentException("sensors must list at least one sensor");
        }
        for (String s : sensors) {
            if (s.isBlank()) {
                throw new IllegalArgumentException("sensor names must not be blank");
            }
        }
    }

    /**
     * Whether this activity uses the sensor the query names (see {@link PiagetCatalog#findSensor}).
     *
     * @param query a sensor name, the part before its parenthesis, or the part inside it
     * @return true if one of the row's sensors matches
     */
    public boolean usesSensor(String query) {
        return sensors.stream().anyMatch(s -> Names.sensorMatches(s, query));
    }

    /**
     * @param substage a substage number
     * @return the substage
     * @throws IllegalArgumentException if it is outside 1..6
     */
    static int checkSubstage(int substage) {
        if (substage < MIN_SUBSTAGE || substage > MAX_SUBSTAGE) {
            throw new IllegalArgumentException("substage must be in " + MIN_SUBSTAGE + ".." + MAX_SUBSTAGE
                    + ", got " + substage);
        }
        return substage;
    }
}
