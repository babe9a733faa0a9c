package io.github.conaim.piaget;

import io.github.conaim.core.io.AtomicFiles;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.stream.Collectors;

/**
 * Generates {@code docs/piaget-catalog.md} from the catalog, so the document cannot drift from the
 * data: a summary of row counts per table, then each thesis table with its heading, caption and
 * rows. The output depends only on the catalog (no dates), so regenerating it is reproducible.
 */
public final class CatalogMarkdown {

    /** Where the generated document lives in the repository. */
    public static final String DOC_PATH = "docs/piaget-catalog.md";

    private CatalogMarkdown() {
    }

    /**
     * @param catalog the catalog
     * @return the whole catalog as Markdown
     */
    public static String render(PiagetCatalog catalog) {
        return render(catalog, catalog.entries());
    }

    /**
     * @param catalog the catalog the rows come from (for table headings and captions)
     * @param rows    the rows to include; tables with none are left out
     * @return the rows as Markdown, grouped by table in the catalog's table order
     */
    public static String render(PiagetCatalog catalog, List<CatalogEntry> rows) {
        StringBuilder sb = new StringBuilder();
        sb.append("# Piagetian sensorimotor experiments: the catalog\n\n");
        sb.append("<!-- Generated from src/main/resources/io/github/conaim/piaget/catalog.json by ")
          .append("io.github.conaim.piaget.CatalogMarkdown; do not edit by hand. Regenerate with\n")
          .append("     scripts/conaim catalog --update-docs ").append(DOC_PATH).append(" -->\n\n");
        sb.append("Every activity row of Tables 5.1-5.11 of Berto (2020), Chapter 5 \"Proposed Sensorimotor ")
          .append("Experiments\", as the library holds it (`io.github.conaim.piaget.PiagetCatalog`). ")
          .append("Query it with `scripts/conaim catalog [--ability A] [--substage N] [--sensor S] ")
          .append("[--format table|json|markdown]`. ")
          .append("How the rows were reconstructed from the PDF text, and which were uncertain: ")
          .append("[piaget-catalog-notes.md](piaget-catalog-notes.md).\n\n");
        if (!catalog.description().isBlank()) {
            sb.append("Source: ").append(escape(catalog.description())).append(".\n\n");
        }

        Map<String, List<CatalogEntry>> byTable = rows.stream()
                .collect(Collectors.groupingBy(CatalogEntry::table));
        sb.append("| Table | Ability | Rows | Substages |\n|---|---|---:|---|\n");
        int total = 0;
        for (CatalogTable t : catalog.tables()) {
            List<CatalogEntry> r = byTable.get(t.table());
            if (r == null) {
                continue;
            }
            total += r.size();
            String substages = new TreeSet<>(r.stream().map(CatalogEntry::substage).collect(Collectors.toList()))
                    .stream().map(String::valueOf).collect(Collectors.joining(", "));
            sb.append("| [").append(t.table()).append("](#").append(anchor(t)).append(") | ")
              .append(escape(t.ability().thesisName())).append(" | ").append(r.size()).append(" | ")
              .append(substages).append(" |\n");
        }
        sb.append("| **Total** | | **").append(total).append("** | |\n");

        for (CatalogTable t : catalog.tables()) {
            List<CatalogEntry> r = byTable.get(t.table());
            if (r == null) {
                continue;
            }
            sb.append("\n## ").append(title(t)).append("\n\n");
            sb.append("Ability: **").append(escape(t.ability().thesisName())).append("** (`")
              .append(t.ability().name()).append("`). ");
            sb.append("Table ").append(t.table()).append(": ").append(escape(t.caption())).append(".\n\n");
            sb.append("| Sub-stage | Activity | Expected result | Comments | Sensors |\n");
            sb.append("|:---:|---|---|---|---|\n");
            for (CatalogEntry e : r) {
                sb.append("| ").append(e.substage())
                  .append(" | ").append(escape(e.activity()))
                  .append(" | ").append(escape(e.expectedResult()))
                  .append(" | ").append(escape(e.comments()))
                  .append(" | ").append(escape(String.join(", ", e.sensors())))
                  .append(" |\n");
            }
        }
        return sb.toString();
    }

    private static String title(CatalogTable t) {
        return "Table " + t.table() + ": " + escape(t.heading());
    }

    /** GitHub's heading anchor: lower case, punctuation dropped, spaces to hyphens. */
    private static String anchor(CatalogTable t) {
        return title(t).replace("\\", "").toLowerCase(java.util.Locale.ROOT)
                .replaceAll("[^a-z0-9 \\-]", "").replace(' ', '-');
    }

    /** Makes cell text safe inside a Markdown table row. */
    static String escape(String s) {
        return s.replace("\\", "\\\\").replace("|", "\\|").replace("\r", " ").replace("\n", " ");
    }

    /**
     * Writes the whole catalog's Markdown to {@code target} atomically: a temporary file in the same
     * directory, then a rename over the target, so readers never see a half-written document.
     *
     * @param catalog the catalog
     * @param target  the file to write
     * @throws IOException if it cannot be written
     */
    public static void write(PiagetCatalog catalog, Path target) throws IOException {
        writeAtomically(target, render(catalog));
    }

    static void writeAtomically(Path target, String content) throws IOException {
        try {
            AtomicFiles.writeString(target, content);
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
    }
}
