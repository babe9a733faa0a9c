package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.PiagetCatalog;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;

/**
 * Generates the list of declared designs in {@code docs/methodology.md}: the text between
 * {@link #BEGIN} and {@link #END} is produced from a {@link DesignRegistry}, so it cannot drift from
 * the code; the rest of the document is written by hand. The output depends only on the designs and
 * the catalog, so regenerating it is reproducible.
 */
public final class MethodologyDoc {

    /** Where the document lives in the repository. */
    public static final String DOC_PATH = "docs/methodology.md";
    /** The line that opens the generated section. */
    public static final String BEGIN = "<!-- BEGIN GENERATED: designs (io.github.conaim.app.designdoc.MethodologyDoc;"
            + " regenerate with scripts/conaim design --update-docs " + DOC_PATH + ") -->";
    /** The line that closes it. */
    public static final String END = "<!-- END GENERATED: designs -->";

    private MethodologyDoc() {
    }

    /**
     * @param registry the designs
     * @param catalog  the catalog their purposes link into
     * @return the generated section, from {@link #BEGIN} to {@link #END} inclusive, newline-terminated
     */
    public static String section(DesignRegistry registry, PiagetCatalog catalog) {
        StringBuilder sb = new StringBuilder(BEGIN).append("\n\n");
        sb.append("| Design | Title | Catalog rows | Sensors | Modules | Codelets | Memories | Criteria | Deployment |\n");
        sb.append("|---|---|---|---|---:|---:|---:|---:|---|\n");
        for (ExperimentDesign d : registry.designs()) {
            DesignCheck c = d.check(catalog);
            String rows = c.activities().stream().map(e -> "T" + e.table() + "/" + e.substage() + " " + shortActivity(e))
                    .collect(Collectors.joining("; "));
            String sensors = d.robotics().sensors().stream().map(s -> s.name() + standsFor(d, s.name()))
                    .collect(Collectors.joining(", "));
            sb.append("| [").append(d.id()).append("](#").append(d.id().toLowerCase(java.util.Locale.ROOT)).append(") | ")
              .append(esc(d.title())).append(" | ").append(esc(rows)).append(" | ").append(esc(sensors)).append(" | ")
              .append(d.modules().size()).append(" | ").append(d.course().steps().size()).append(" | ")
              .append(d.course().memories().size()).append(" | ").append(d.criteria().size()).append(" | ")
              .append(d.isDeclaredStructure() ? "declared structure" : "real wiring")
              .append(c.ok() ? "" : " (**check fails**)").append(" |\n");
        }
        for (ExperimentDesign d : registry.designs()) {
            design(sb, d, d.check(catalog));
        }
        sb.append('\n').append(END).append('\n');
        return sb.toString();
    }

    private static void design(StringBuilder sb, ExperimentDesign d, DesignCheck c) {
        sb.append("\n### ").append(d.id()).append("\n\n");
        sb.append("**").append(esc(d.title())).append("**");
        if (!d.sources().isBlank()) {
            sb.append(" (").append(esc(d.sources())).append(")");
        }
        sb.append(". Show it with `scripts/conaim design ").append(d.id()).append(" [--format dot|json] [--png FILE]`.\n\n");

        sb.append("1. **Purpose.** ").append(esc(d.purpose().proposition())).append(" Catalog: ");
        sb.append(c.activities().stream().map(e -> "Table " + e.table() + " substage " + e.substage() + " \""
                + esc(e.activity()) + "\" (expected: " + esc(e.expectedResult()) + ")").collect(Collectors.joining("; ")));
        sb.append(".\n");

        RoboticsEquivalent r = d.robotics();
        sb.append("2. **Robotics equivalent.** ").append(esc(r.environment())).append(". Sensors: ")
          .append(r.sensors().stream().map(x -> x.name() + " (" + esc(x.description()) + ")").collect(Collectors.joining("; ")))
          .append(". Actuators: ").append(r.actuators().stream().map(Device::name).collect(Collectors.joining(", ")))
          .append(".");
        for (SensorSubstitution s : r.substitutions()) {
            sb.append(" ").append(esc(s.catalogSensor())).append(" → ").append(s.standIn().orElse("not provided"))
              .append(": ").append(esc(s.reason())).append(".");
        }
        sb.append('\n');

        sb.append("3. **CONAIM modules.** ").append(d.modules().stream()
                .map(m -> m.module().thesisName() + " (" + esc(m.role()) + ")").collect(Collectors.joining("; ")))
          .append(".\n");

        sb.append("4. **Temporal course**, one cognitive cycle in this order:\n\n");
        sb.append("   | # | Phase | Codelet | Reads | Writes | Devices |\n   |---:|---|---|---|---|---|\n");
        int n = 1;
        for (CourseStep s : d.course().steps()) {
            sb.append("   | ").append(n++).append(" | ").append(s.phase()).append(" | ").append(esc(s.codelet()))
              .append(" | ").append(list(s.reads())).append(" | ").append(list(concat(s.writes(), s.broadcasts())))
              .append(" | ").append(list(s.devices())).append(" |\n");
        }
        List<String> given = d.course().memories().stream().filter(DeclaredMemory::given).map(DeclaredMemory::name).toList();
        List<String> containers = d.course().memories().stream().filter(m -> m.kind() == MemoryKind.CONTAINER)
                .map(DeclaredMemory::name).toList();
        sb.append("\n   Given (set at deployment): ").append(given.isEmpty() ? "none" : String.join(", ", given))
          .append(". Memory containers: ").append(containers.isEmpty() ? "none" : String.join(", ", containers))
          .append(".\n");

        sb.append("5. **Deployment.** ").append(esc(d.deployment().description())).append("; the built mind ")
          .append(c.deployment().matches() ? "matches the course" : "does **not** match the course: "
                  + esc(String.join("; ", c.deployment().differences()))).append(".\n");

        sb.append("6. **Evaluation criteria:**\n\n   | Criterion | Pass when | Meaning |\n   |---|---|---|\n");
        for (EvaluationCriterion e : d.criteria()) {
            sb.append("   | ").append(esc(e.name())).append(" | `").append(e.condition()).append("` | ")
              .append(esc(e.description())).append(" |\n");
        }
    }

    private static String standsFor(ExperimentDesign d, String device) {
        List<String> f = d.robotics().substitutions().stream().filter(s -> device.equals(s.device()))
                .map(s -> s.catalogSensor().replaceAll(" \\(.*\\)", "")).toList();
        return f.isEmpty() ? "" : " (for " + String.join(", ", f) + ")";
    }

    private static String shortActivity(CatalogEntry e) {
        String a = e.activity();
        return a.length() <= 40 ? a : a.substring(0, 37) + "...";
    }

    private static List<String> concat(List<String> a, List<String> b) {
        List<String> out = new java.util.ArrayList<>(a);
        out.addAll(b);
        return out;
    }

    private static String list(List<String> names) {
        return names.isEmpty() ? "-" : esc(String.join(", ", names));
    }

    static String esc(String s) {
        return s.replace("\\", "\\\\").replace("|", "\\|").replace("\r", " ").replace("\n", " ");
    }

    /**
     * @param document a whole document
     * @return the generated section it contains, from {@link #BEGIN} to {@link #END} inclusive
     * @throws IllegalArgumentException if the markers are missing or out of order
     */
    public static String extract(String document) {
        int b = document.indexOf(BEGIN);
        int e = document.indexOf(END);
        if (b < 0 || e < b) {
            throw new IllegalArgumentException("the document has no generated designs section: it needs the line '"
                    + BEGIN + "' and, after it, '" + END + "'");
        }
        return document.substring(b, e + END.length()) + "\n";
    }

    /**
     * Replaces the generated section of {@code file} atomically, keeping the hand-written rest.
     *
     * @param file     the document, e.g. {@value #DOC_PATH}
     * @param registry the designs
     * @param catalog  the catalog
     * @throws IllegalArgumentException naming the file if it does not exist or lacks the markers
     * @throws UncheckedIOException     if it cannot be read or written
     */
    public static void update(Path file, DesignRegistry registry, PiagetCatalog catalog) {
        String doc;
        try {
            doc = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": does not exist; the generated section goes into an existing"
                    + " document between the lines '" + BEGIN + "' and '" + END + "'", e);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        String old;
        try {
            old = extract(doc);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage(), e);
        }
        int b = doc.indexOf(BEGIN);
        String rest = doc.substring(b + old.length() - 1);
        AtomicFiles.writeString(file, doc.substring(0, b) + section(registry, catalog).stripTrailing() + rest);
    }
}
