package io.github.conaim.app.designdoc;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.app.report.Figures;
import io.github.conaim.experiment.ConfigField;
import io.github.conaim.experiment.thesis.ThesisDeployments;
import io.github.conaim.piaget.design.DesignRegistry;
import io.github.conaim.piaget.design.ExperimentDesign;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The docs made from code alone stay what the code makes: the design graphs of docs/designs, PNG
 * and SVG (the designs section of docs/methodology.md and docs/piaget-catalog.md have their own
 * tests, MethodologyDocTest and CatalogMarkdownTest), and the table of config.json's fields in
 * docs/reproduction-howto.md, which {@link ConfigField#markdownTable()} writes (regenerated in place by
 * {@code mvn -o test -Dtest=GeneratedDocsTest -Dconaim.updateDocs=true}). Docs made from runs are not
 * compared: they name the command that made them in their header. Every figure under docs has its SVG
 * beside it.
 */
class GeneratedDocsTest {

    /** The document that holds the table of parameters. */
    static final Path PARAMETERS_DOC = Path.of("docs", "reproduction-howto.md");
    /** How to regenerate it. */
    static final String UPDATE = "mvn -o test -Dtest=GeneratedDocsTest -Dconaim.updateDocs=true";
    /** The line before the table. */
    static final String BEGIN = "<!-- BEGIN GENERATED: parameters (io.github.conaim.experiment.ConfigField.markdownTable();"
            + " regenerate with " + UPDATE + ") -->";
    /** The line after it. */
    static final String END = "<!-- END GENERATED: parameters -->";

    /** @return the text between the markers of {@code doc} */
    static String tableOf(String doc) {
        int from = doc.indexOf(BEGIN);
        int to = doc.indexOf(END);
        if (from < 0 || to < from) {
            throw new AssertionError(PARAMETERS_DOC + " has no generated table of parameters between " + BEGIN + " and "
                    + END);
        }
        return doc.substring(from + BEGIN.length() + 1, to);
    }

    /** @return {@code doc} with the text between the markers (the markers kept) replaced by {@code table} */
    static String withTable(String doc, String table) {
        String old = tableOf(doc);
        int at = doc.indexOf(BEGIN) + BEGIN.length() + 1;
        return doc.substring(0, at) + table + doc.substring(at + old.length());
    }

    @Test
    void theTableOfParametersIsWhatTheFieldListWrites() throws IOException {
        String doc = Files.readString(PARAMETERS_DOC);
        String table = ConfigField.markdownTable();
        if (Boolean.getBoolean("conaim.updateDocs") && !table.equals(tableOf(doc))) {
            Files.writeString(PARAMETERS_DOC, withTable(doc, table));
            doc = Files.readString(PARAMETERS_DOC);
        }
        assertEquals(table, tableOf(doc), PARAMETERS_DOC + "'s table of parameters is stale: run " + UPDATE);
    }

    @Test
    void theTableHasARowPerFieldAndReplacesOnlyItsSection() {
        String table = ConfigField.markdownTable();
        assertEquals(ConfigField.ALL.size() + 2, table.split("\n").length, table);
        for (ConfigField<?> f : ConfigField.ALL) {
            assertTrue(table.contains("\n| `" + f.name() + "` | `"), f.name());
        }
        assertTrue(table.contains("| `tau` | `5` | [2, 20], and the Q table"), table);
        assertTrue(table.contains("| `turnLeftWheels` | `[0.0, 2.0]` | two speeds, each in [-12, 12] rad/s"), table);
        String doc = "# x\n\nbefore\n" + BEGIN + "\nstale\n" + END + "\nafter\n";
        assertEquals("# x\n\nbefore\n" + BEGIN + "\nnew\n" + END + "\nafter\n", withTable(doc, "new\n"));
    }

    @Test
    void everyDesignGraphIsWhatTheDesignCommandDraws(@TempDir Path dir) throws IOException {
        DesignRegistry registry = ThesisDeployments.registry();
        List<Path> pngs;
        try (Stream<Path> l = Files.list(Path.of("docs", "designs"))) {
            pngs = l.filter(p -> p.toString().endsWith(".png")).sorted().toList();
        }
        assertTrue(pngs.size() >= 3, "docs/designs: " + pngs);
        for (Path committed : pngs) {
            String id = committed.getFileName().toString().replace(".png", "");
            ExperimentDesign d = registry.find(id).orElseThrow(() -> new AssertionError(committed + ": no design " + id));
            Path drawn = dir.resolve(id + ".png");
            MindGraphPng.write(d.graph(), d.id() + ": " + d.title(), drawn);
            assertArrayEquals(Files.readAllBytes(committed), Files.readAllBytes(drawn),
                    committed + " is stale: run scripts/conaim design " + id + " --png " + committed);
            assertArrayEquals(Files.readAllBytes(Figures.svgOf(committed)), Files.readAllBytes(Figures.svgOf(drawn)),
                    Figures.svgOf(committed) + " is stale: run scripts/conaim design " + id + " --png " + committed);
        }
    }

    @Test
    void everyFigureUnderDocsHasItsSvgBesideIt() throws IOException {
        List<Path> pngs;
        try (Stream<Path> l = Files.walk(Path.of("docs"))) {
            pngs = l.filter(p -> p.toString().endsWith(".png")).sorted().toList();
        }
        assertTrue(pngs.size() > 100, "docs holds the reports' figures: " + pngs.size());
        for (Path png : pngs) {
            assertTrue(Files.isRegularFile(Figures.svgOf(png)), png + " has no SVG beside it: run the command that"
                    + " made it again (docs/reproduction-howto.md)");
        }
        try (Stream<Path> l = Files.walk(Path.of("docs"))) {
            for (Path svg : l.filter(p -> p.toString().endsWith(".svg")).toList()) {
                String name = svg.getFileName().toString();
                assertTrue(Files.isRegularFile(svg.resolveSibling(name.substring(0, name.length() - 4) + ".png")),
                        svg + " has no PNG: a figure the code no longer draws");
            }
        }
    }

    @Test
    void docsMadeFromRunsNameTheCommandThatMadeThem() throws IOException {
        for (String doc : List.of("docs/reproduction.md", "docs/reproduction-piaget.md", "docs/validation.md")) {
            List<String> head = Files.readAllLines(Path.of(doc)).subList(0, 8); // title, headline, verdict, command
            assertTrue(head.stream().anyMatch(l -> l.contains("Generated by `") && l.contains("conaim ")),
                    doc + " must say in its header which command generated it: " + head);
        }
    }
}
