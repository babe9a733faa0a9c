package io.github.conaim.piaget;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.stream.Collectors;

/**
 * The catalog of Piagetian sensorimotor experiments: every activity row of the thesis's Tables
 * 5.1-5.11, in the thesis's order. Immutable; load the bundled copy with {@link #loadDefault()} or
 * another file with {@link #load(Path)}. Every row is validated on load (substage in 1..6, at least
 * one sensor, known ability matching its table, non-blank activity and expected result).
 */
public final class PiagetCatalog {

    /** Class-path location of the bundled catalog. */
    public static final String RESOURCE = "/io/github/conaim/piaget/catalog.json";

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(PiagetCatalog.class);

    private final String source;
    private final String description;
    private final List<CatalogTable> tables;
    private final List<CatalogEntry> entries;

    private PiagetCatalog(String source, CatalogReader.Content content) {
        this.source = source;
        this.description = content.description();
        this.tables = content.tables();
        this.entries = content.entries();
    }

    /**
     * Loads the catalog bundled with the library.
     *
     * @return the catalog
     * @throws IllegalStateException if the resource is missing (a packaging defect)
     */
    public static PiagetCatalog loadDefault() {
        return Bundled.CATALOG;
    }

    /**
     * Loads and validates a catalog file.
     *
     * @param file the JSON file
     * @return the catalog
     * @throws CatalogFormatException naming the file, JSON path, field and value when it is invalid
     *                                or cannot be read
     */
    public static PiagetCatalog load(Path file) {
        String name = file.toString();
        try (InputStream in = Files.newInputStream(file)) {
            return load(in, name);
        } catch (NoSuchFileException e) {
            throw new CatalogFormatException(name, null, null, null, "does not exist", e);
        } catch (IOException e) {
            throw new CatalogFormatException(name, null, null, null, "cannot be read: " + e.getMessage(), e);
        }
    }

    /**
     * Loads and validates a catalog from a stream (not closed here).
     *
     * @param in         the JSON text
     * @param sourceName the name used in error messages
     * @return the catalog
     * @throws CatalogFormatException when the content is invalid
     */
    public static PiagetCatalog load(InputStream in, String sourceName) {
        Objects.requireNonNull(in, "in");
        PiagetCatalog c = new PiagetCatalog(sourceName, CatalogReader.read(in, sourceName));
        LOG.debug("loaded {} catalog rows in {} tables from {}", c.entries.size(), c.tables.size(), sourceName);
        return c;
    }

    /** @return where the catalog was loaded from */
    public String source() {
        return source;
    }

    /** @return the catalog's own statement of its provenance (its "source" field), possibly empty */
    public String description() {
        return description;
    }

    /** @return the tables, in the thesis's order */
    public List<CatalogTable> tables() {
        return tables;
    }

    /**
     * @param number a table number such as "5.4"
     * @return the table, if the catalog has it
     */
    public Optional<CatalogTable> table(String number) {
        return tables.stream().filter(t -> t.table().equals(number)).findFirst();
    }

    /** @return every row, in the thesis's order */
    public List<CatalogEntry> entries() {
        return entries;
    }

    /**
     * @param query the filter
     * @return the matching rows, in the thesis's order
     */
    public List<CatalogEntry> find(CatalogQuery query) {
        return entries.stream().filter(query).collect(Collectors.toUnmodifiableList());
    }

    /**
     * @param ability an ability
     * @return its rows
     */
    public List<CatalogEntry> byAbility(Ability ability) {
        return find(CatalogQuery.all().ability(ability));
    }

    /**
     * @param substage a substage, 1..6
     * @return its rows
     * @throws IllegalArgumentException if the substage is outside 1..6
     */
    public List<CatalogEntry> bySubstage(int substage) {
        return find(CatalogQuery.all().substage(substage));
    }

    /**
     * @param sensor a sensor name as {@link CatalogEntry#usesSensor} matches it
     * @return the rows that use it
     */
    public List<CatalogEntry> bySensor(String sensor) {
        return find(CatalogQuery.all().sensor(sensor));
    }

    /** @return the distinct abilities, in order of first appearance */
    public List<Ability> abilities() {
        return List.copyOf(entries.stream().map(CatalogEntry::ability)
                .collect(Collectors.toCollection(LinkedHashSet::new)));
    }

    /** @return the distinct sensor names, in order of first appearance */
    public List<String> sensors() {
        return List.copyOf(entries.stream().flatMap(e -> e.sensors().stream())
                .collect(Collectors.toCollection(LinkedHashSet::new)));
    }

    /**
     * Resolves what a user typed to one of the catalog's sensors: its full name, the part before
     * the parenthesis ("tact") or inside it ("microphone"), in any case.
     *
     * @param query the typed name
     * @return the catalog's sensor name, or empty if none matches
     */
    public Optional<String> findSensor(String query) {
        return sensors().stream().filter(s -> Names.sensorMatches(s, query)).findFirst();
    }

    /** @return the number of rows of each table, in table order */
    public Map<String, Integer> rowCounts() {
        Map<String, Integer> counts = new LinkedHashMap<>();
        tables.forEach(t -> counts.put(t.table(), 0));
        entries.forEach(e -> counts.merge(e.table(), 1, Integer::sum));
        return counts;
    }

    /**
     * @param table a table number
     * @return the rows of that table
     */
    public List<CatalogEntry> rowsOf(String table) {
        return entries.stream().filter(e -> e.table().equals(table)).collect(Collectors.toUnmodifiableList());
    }

    @Override
    public String toString() {
        return "PiagetCatalog[" + source + ", " + tables.size() + " tables, " + entries.size() + " rows]";
    }

    /** Loads the bundled catalog once, on first use. */
    private static final class Bundled {
        static final PiagetCatalog CATALOG = read();

        private static PiagetCatalog read() {
            try (InputStream in = PiagetCatalog.class.getResourceAsStream(RESOURCE)) {
                if (in == null) {
                    throw new IllegalStateException("catalog resource " + RESOURCE + " is missing from the class path");
                }
                return load(in, "classpath:" + RESOURCE);
            } catch (IOException e) {
                throw new UncheckedIOException("cannot read catalog resource " + RESOURCE, e);
            }
        }
    }
}
