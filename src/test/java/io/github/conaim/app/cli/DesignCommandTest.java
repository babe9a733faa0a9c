package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.conaim.app.designdoc.MethodologyDoc;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DesignCommandTest {

    private static CliRun run(String... args) {
        return CliRun.of(args);
    }

    private static final String KNOWN = "known designs: VALIDATION, EXP01, EXP02, EXP03, EXP04, EXP05, EXP06, TOUCH, SOUND, TRACK";

    @Test
    void listsTheTenDesigns() {
        CliRun r = run("design", "--list");
        assertEquals(0, r.exit(), r.err());
        List<String> ids = r.out().lines().map(l -> l.split("\\s+")[0]).toList();
        assertEquals(List.of("VALIDATION", "EXP01", "EXP02", "EXP03", "EXP04", "EXP05", "EXP06", "TOUCH", "SOUND",
                "TRACK"), ids);
        // the experiment package's ThesisDeployments supplies the real minds of the thesis's designs through
        // META-INF/services; the Piagetian designs deploy their declared structure
        for (String line : r.out().lines().toList()) {
            boolean thesis = !(line.startsWith("TOUCH") || line.startsWith("SOUND") || line.startsWith("TRACK"));
            assertTrue(line.endsWith(thesis ? "[real wiring]" : "[declared structure]"), line);
        }
    }

    @Test
    void textShowsTheSixStepsInOrderAndTheCheck() {
        CliRun r = run("design", "exp02");
        assertEquals(0, r.exit(), r.err());
        String[] headings = {"1. Purpose", "2. Robotics equivalent", "3. CONAIM modules",
            "4. Temporal course", "5. Deployment", "6. Evaluation criteria", "Check: ok"};
        int at = -1;
        for (String h : headings) {
            int i = r.out().indexOf("\n" + h);
            assertTrue(i > at, "'" + h + "' missing or out of order");
            at = i;
        }
        assertTrue(r.out().startsWith("EXP02: Attentive agent, go to salience"), r.out());
        assertTrue(r.out().contains("Tact (pressure sensors) -> Sonar"), r.out());
        assertTrue(r.out().contains("11. StateDiscretiser reads SALIENCE_MAP, SONAR, writes STATE"), r.out());
        assertTrue(r.out().contains("12. Learner reads STATE, writes ACTION"), r.out());
        assertTrue(r.out().contains("Built mind matches the temporal course"), r.out());
    }

    @Test
    void dotFormatPrintsTheGraph() {
        CliRun r = run("design", "VALIDATION", "--format", "dot");
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().startsWith("digraph \"VALIDATION: "), r.out());
        assertTrue(r.out().trim().endsWith("}"));
        assertTrue(r.out().contains("\"GetLaserCodelet\" -> \"LASER\";"), r.out());
    }

    @Test
    void jsonFormatHasTheSixStepsAndTheGraph() throws IOException {
        CliRun r = run("design", "EXP01", "--format", "json");
        assertEquals(0, r.exit(), r.err());
        JsonNode n = new ObjectMapper().readTree(r.out());
        List<String> keys = new ArrayList<>();
        n.fieldNames().forEachRemaining(keys::add);
        assertEquals(List.of("id", "title", "sources", "purpose", "robotics", "modules", "course", "deployment",
                "criteria", "check"), keys);
        assertEquals("EXP01", n.get("id").asText());
        assertEquals(2, n.get("purpose").get("activities").size());
        assertTrue(n.get("robotics").get("substitutions").get(1).get("device").isNull(), "hearing is left out in EXP01");
        JsonNode g = n.get("deployment").get("graph");
        // ground truth, sonar, state discretiser, learner, 4 behaviours, motor; GROUND_TRUTH SONAR STATE ACTION WheelsContainer
        assertEquals(9, g.get("codelets").size());
        assertEquals(5, g.get("memories").size());
        assertEquals("LEARNING", g.get("codelets").get(2).get("phase").asText());
        assertTrue(n.get("deployment").get("matchesCourse").asBoolean());
        assertTrue(n.get("check").get("ok").asBoolean());
    }

    @Test
    void pngIsWrittenAndDecodes(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("exp05.png");
        CliRun r = run("design", "EXP05", "--format", "dot", "--png", png.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().startsWith("digraph"), "stdout stays the DOT text");
        assertTrue(r.err().startsWith("wrote " + png + " (") && r.err().trim().endsWith(" and " + dir.resolve("exp05.svg")),
                r.err());
        assertTrue(Files.isRegularFile(dir.resolve("exp05.svg")));
        BufferedImage img = ImageIO.read(png.toFile());
        assertNotNull(img);
        assertTrue(r.err().contains(img.getWidth() + "x" + img.getHeight() + " px"), r.err());
    }

    @Test
    void badArgumentsExitWith2AndSayWhy() {
        CliRun unknown = run("design", "EXP07");
        assertEquals(2, unknown.exit());
        assertEquals("conaim: unknown design 'EXP07'; " + KNOWN, unknown.err().trim());
        CliRun none = run("design");
        assertEquals(2, none.exit());
        assertEquals("conaim: give a design ID or --list; " + KNOWN, none.err().trim());
        CliRun format = run("design", "EXP02", "--format", "svg");
        assertEquals(2, format.exit());
        assertEquals("conaim: --format: expected one of [TEXT, DOT, JSON] (case-insensitive) but was 'svg'",
                format.err().trim());
        assertEquals(2, run("design", "--list", "EXP02").exit());
        assertEquals(2, run("design", "EXP02", "--update-docs", "x.md").exit());
    }

    @Test
    void writeDocRegeneratesTheSectionOfACopy(@TempDir Path dir) throws IOException {
        Path copy = dir.resolve("methodology.md");
        String original = Files.readString(Path.of(MethodologyDoc.DOC_PATH));
        String stale = original.replace("\n### EXP02\n", "\n### STALE\n");
        assertTrue(!stale.equals(original));
        Files.writeString(copy, stale);
        CliRun r = run("design", "--update-docs", copy.toString());
        assertEquals(0, r.exit(), r.err());
        assertEquals("wrote " + copy + " (its designs section, 10 designs)", r.out().trim());
        assertEquals(original, Files.readString(copy));
        CliRun missing = run("design", "--update-docs", dir.resolve("none.md").toString());
        assertEquals(2, missing.exit());
        assertTrue(missing.err().contains("does not exist"), missing.err());
    }
}
