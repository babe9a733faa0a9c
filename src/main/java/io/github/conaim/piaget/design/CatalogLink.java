package io.github.conaim.piaget.design;

import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.PiagetCatalog;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.stream.Collectors;

/**
 * A reference from a design's purpose (step 1 of Fig. 5.1) to one activity row of the catalog: the
 * thesis table, the substage and the activity text, plus the expected result when the activity
 * alone is ambiguous (Table 5.1 has three substage-1 rows "Position robot in front of an object at
 * 25 cm"). Texts compare ignoring case and runs of white space.
 *
 * @param table          the thesis table, e.g. "5.2" (Table 7.1 reprints Table 5.2)
 * @param substage       the sensorimotor substage, 1..6
 * @param activity       the Activity column
 * @param expectedResult the Expected result column, or null when the activity is unambiguous
 */
public record CatalogLink(String table, int substage, String activity, String expectedResult) {

    /** Checks that table and activity are given. */
    public CatalogLink {
        Objects.requireNonNull(table, "table");
        Objects.requireNonNull(activity, "activity");
        if (table.isBlank() || activity.isBlank()) {
            throw new IllegalArgumentException("a catalog link needs a table and an activity, got table '"
                    + table + "', activity '" + activity + "'");
        }
    }

    /**
     * @param table    the thesis table
     * @param substage the substage
     * @param activity the Activity column
     * @return a link that needs no expected result to be unambiguous
     */
    public static CatalogLink of(String table, int substage, String activity) {
        return new CatalogLink(table, substage, activity, null);
    }

    /**
     * Finds the row this link names.
     *
     * @param catalog the catalog
     * @return the row
     * @throws DesignException if no row matches, or several do, naming the link and the candidates
     */
    public CatalogEntry resolve(PiagetCatalog catalog) {
        List<CatalogEntry> table = catalog.rowsOf(this.table);
        if (table.isEmpty()) {
            throw new DesignException(this + ": the catalog has no Table " + this.table + "; its tables are "
                    + catalog.tables().stream().map(t -> t.table()).collect(Collectors.joining(", ")));
        }
        List<CatalogEntry> stage = table.stream().filter(e -> e.substage() == substage).toList();
        if (stage.isEmpty()) {
            throw new DesignException(this + ": Table " + this.table + " has no substage-" + substage + " rows");
        }
        List<CatalogEntry> hits = stage.stream()
                .filter(e -> same(e.activity(), activity))
                .filter(e -> expectedResult == null || same(e.expectedResult(), expectedResult))
                .toList();
        if (hits.isEmpty()) {
            throw new DesignException(this + ": no row of Table " + this.table + " substage " + substage
                    + " matches; its rows are " + describe(stage));
        }
        if (hits.size() > 1) {
            throw new DesignException(this + ": " + hits.size() + " rows of Table " + this.table + " substage "
                    + substage + " match; give the expected result, one of " + hits.stream()
                    .map(e -> "'" + e.expectedResult() + "'").collect(Collectors.joining(", ")));
        }
        return hits.get(0);
    }

    private static String describe(List<CatalogEntry> rows) {
        return rows.stream().map(e -> "'" + e.activity() + "' -> '" + e.expectedResult() + "'")
                .collect(Collectors.joining("; "));
    }

    private static boolean same(String a, String b) {
        return norm(a).equals(norm(b));
    }

    private static String norm(String s) {
        return s.trim().replaceAll("\\s+", " ").toLowerCase(Locale.ROOT);
    }

    @Override
    public String toString() {
        return "Table " + table + " substage " + substage + " '" + activity + "'"
                + (expectedResult == null ? "" : " (expected '" + expectedResult + "')");
    }
}
