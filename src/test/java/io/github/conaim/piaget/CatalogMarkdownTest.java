package io.github.conaim.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CatalogMarkdownTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void committedDocumentIsWhatTheGeneratorProduces() throws IOException {
        Path doc = Path.of(CatalogMarkdown.DOC_PATH);
        assertTrue(Files.exists(doc), "run from the project root; missing " + doc.toAbsolutePath());
        assertEquals(CatalogMarkdown.render(catalog), Files.readString(doc, StandardCharsets.UTF_8),
                "docs/piaget-catalog.md is stale: run scripts/conaim catalog --update-docs docs/piaget-catalog.md");
    }

    @Test
    void everyRowBecomesOneTableLine() {
        String md = CatalogMarkdown.render(catalog);
        long rowLines = md.lines().filter(l -> l.matches("\\| [1-6] \\| .*")).count();
        assertEquals(67, rowLines);
        for (CatalogTable t : catalog.tables()) {
            assertTrue(md.contains("\n## Table " + t.table() + ": " + t.heading() + "\n"), t.table());
        }
        assertTrue(md.contains("| **Total** | | **67** | |"));
    }

    @Test
    void filteredRenderingKeepsOnlyTablesWithRows() {
        String md = CatalogMarkdown.render(catalog, catalog.bySubstage(1));
        assertTrue(md.contains("## Table 5.1: Track objects"));
        assertTrue(md.contains("## Table 5.3: Handle objects"));
        assertTrue(!md.contains("## Table 5.4"), "5.4 has no substage-1 rows");
        assertTrue(md.contains("| **Total** | | **6** | |"));
    }

    @Test
    void pipesInCellsAreEscaped() {
        assertEquals("a \\| b", CatalogMarkdown.escape("a | b"));
        assertEquals("x y", CatalogMarkdown.escape("x\ny"));
    }

    @Test
    void writeReplacesTheFileAtomicallyAndLeavesNoTemporaryFile(@TempDir Path dir) throws IOException {
        Path target = dir.resolve("sub/catalog.md");
        CatalogMarkdown.write(catalog, target);
        assertEquals(CatalogMarkdown.render(catalog), Files.readString(target));
        Files.writeString(target, "old");
        CatalogMarkdown.write(catalog, target);
        assertEquals(CatalogMarkdown.render(catalog), Files.readString(target));
        try (Stream<Path> files = Files.list(target.getParent())) {
            assertEquals(List.of(target), files.toList());
        }
    }
}
