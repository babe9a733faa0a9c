package io.github.conaim.app.designdoc;

import io.github.conaim.experiment.thesis.ThesisDeployments;

import io.github.conaim.piaget.design.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.piaget.PiagetCatalog;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MethodologyDocTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void committedListOfDesignsIsWhatTheGeneratorProduces() throws IOException {
        Path doc = Path.of(MethodologyDoc.DOC_PATH);
        assertTrue(Files.exists(doc), "run from the project root; missing " + doc.toAbsolutePath());
        assertEquals(MethodologyDoc.section(ThesisDeployments.registry(), catalog),
                MethodologyDoc.extract(Files.readString(doc, StandardCharsets.UTF_8)),
                "docs/methodology.md is stale: run scripts/conaim design --update-docs docs/methodology.md");
    }

    @Test
    void theSectionHasARowAndAHeadingPerDesign() {
        String s = MethodologyDoc.section(DesignRegistry.declared(), catalog);
        for (String id : ThesisDesigns.ids()) {
            assertTrue(s.contains("\n| [" + id + "](#" + id.toLowerCase() + ") | "), id);
            assertTrue(s.contains("\n### " + id + "\n"), id);
        }
        assertTrue(s.contains("| 11 | LEARNING | StateDiscretiser | SALIENCE_MAP, SONAR | STATE | - |"), s);
        assertTrue(s.contains("| 12 | LEARNING | Learner | STATE | ACTION | - |"), s);
        assertTrue(s.startsWith(MethodologyDoc.BEGIN) && s.endsWith(MethodologyDoc.END + "\n"));
    }

    @Test
    void updateReplacesOnlyTheGeneratedSection(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("m.md");
        Files.writeString(f, "# hand\n\nbefore\n" + MethodologyDoc.BEGIN + "\nstale\n" + MethodologyDoc.END + "\nafter\n");
        MethodologyDoc.update(f, DesignRegistry.declared(), catalog);
        String out = Files.readString(f);
        assertTrue(out.startsWith("# hand\n\nbefore\n" + MethodologyDoc.BEGIN));
        assertTrue(out.endsWith(MethodologyDoc.END + "\nafter\n"), out.substring(out.length() - 60));
        assertTrue(!out.contains("stale"));
        assertEquals(MethodologyDoc.section(DesignRegistry.declared(), catalog), MethodologyDoc.extract(out));
        MethodologyDoc.update(f, DesignRegistry.declared(), catalog);
        assertEquals(out, Files.readString(f), "regenerating is idempotent");
    }

    @Test
    void aDocumentWithoutMarkersOrAMissingFileIsAClearError(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("plain.md");
        Files.writeString(f, "# no markers\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> MethodologyDoc.update(f, DesignRegistry.declared(), catalog));
        assertTrue(e.getMessage().startsWith(f + ": the document has no generated designs section"), e.getMessage());
        IllegalArgumentException missing = assertThrows(IllegalArgumentException.class,
                () -> MethodologyDoc.update(dir.resolve("none.md"), DesignRegistry.declared(), catalog));
        assertTrue(missing.getMessage().contains("none.md: does not exist"), missing.getMessage());
    }
}
