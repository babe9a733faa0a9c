package io.github.conaim.piaget;

import java.util.Objects;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.function.Predicate;

/**
 * An immutable filter over catalog rows: by ability, by substage and by sensor, each optional and
 * combined with AND. Start from {@link #all()} and narrow it:
 * {@code CatalogQuery.all().ability(Ability.TRACK_OBJECTS).substage(1)}.
 */
public final class CatalogQuery implements Predicate<CatalogEntry> {

    private static final CatalogQuery ALL = new CatalogQuery(null, 0, null);

    private final Ability ability;
    private final int substage; // 0 = any
    private final String sensor;

    private CatalogQuery(Ability ability, int substage, String sensor) {
        this.ability = ability;
        this.substage = substage;
        this.sensor = sensor;
    }

    /** @return the query that matches every row */
    public static CatalogQuery all() {
        return ALL;
    }

    /**
     * @param a the ability rows must belong to
     * @return a copy of this query restricted to that ability
     */
    public CatalogQuery ability(Ability a) {
        return new CatalogQuery(Objects.requireNonNull(a, "ability"), substage, sensor);
    }

    /**
     * @param n the substage rows must belong to, 1..6
     * @return a copy of this query restricted to that substage
     * @throws IllegalArgumentException if n is outside 1..6
     */
    public CatalogQuery substage(int n) {
        return new CatalogQuery(ability, CatalogEntry.checkSubstage(n), sensor);
    }

    /**
     * @param name a sensor rows must use, matched as {@link CatalogEntry#usesSensor} does
     * @return a copy of this query restricted to that sensor
     * @throws IllegalArgumentException if the name is blank
     */
    public CatalogQuery sensor(String name) {
        if (name == null || Names.key(name).isEmpty()) {
            throw new IllegalArgumentException("sensor must not be blank, got '" + name + "'");
        }
        return new CatalogQuery(ability, substage, name);
    }

    /** @return the ability filter, if any */
    public Optional<Ability> ability() {
        return Optional.ofNullable(ability);
    }

    /** @return the substage filter, if any */
    public OptionalInt substage() {
        return substage == 0 ? OptionalInt.empty() : OptionalInt.of(substage);
    }

    /** @return the sensor filter, if any */
    public Optional<String> sensor() {
        return Optional.ofNullable(sensor);
    }

    @Override
    public boolean test(CatalogEntry e) {
        return (ability == null || e.ability() == ability)
                && (substage == 0 || e.substage() == substage)
                && (sensor == null || e.usesSensor(sensor));
    }

    @Override
    public String toString() {
        return "CatalogQuery[ability=" + ability + ", substage=" + (substage == 0 ? "any" : substage)
                + ", sensor=" + sensor + "]";
    }
}
