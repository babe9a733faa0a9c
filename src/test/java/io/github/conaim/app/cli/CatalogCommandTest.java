package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.conaim.piaget.CatalogMarkdown;
import io.github.conaim.piaget.PiagetCatalog;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CatalogCommandTest {

    private static CliRun run(String... args) {
        return CliRun.of(args);
    }

    private static JsonNode json(CliRun r) throws IOException {
        assertEquals(0, r.exit(), r.err());
        JsonNode n = new ObjectMapper().readTree(r.out());
        assertTrue(n.isArray(), r.out());
        return n;
    }

    private static List<String> texts(JsonNode rows, String field) {
        List<String> out = new ArrayList<>();
        rows.forEach(r -> out.add(r.get(field).asText()));
        return out;
    }

    @Test
    void jsonHasTheRowsAndTheDocumentedKeys() throws IOException {
        JsonNode rows = json(run("catalog", "--ability", "track objects", "--substage", "1", "--format", "json"));
        assertEquals(3, rows.size());
        List<String> keys = new ArrayList<>();
        for (Iterator<String> it = rows.get(0).fieldNames(); it.hasNext();) {
            keys.add(it.next());
        }
        assertEquals(List.of("table", "ability", "substage", "activity", "expectedResult", "comments", "sensors"), keys);
        assertEquals(List.of("Staring at the object", "Track object with the look",
                "Do not follow the object with the look"), texts(rows, "expectedResult"));
        for (JsonNode r : rows) {
            assertEquals("5.1", r.get("table").asText());
            assertEquals("Track objects", r.get("ability").asText());
            assertEquals(1, r.get("substage").asInt());
            assertEquals("Position robot in front of an object at 25 cm", r.get("activity").asText());
            assertEquals("Vision", r.get("sensors").get(0).asText());
        }
    }

    @Test
    void abilityAndSensorAcceptConstantsAndAnyCase() throws IOException {
        JsonNode a = json(run("catalog", "--ability", "SEARCH_FOR_TOUCH_AND_SOUND_SOURCE", "--sensor", "TACT",
                "--format", "JSON"));
        // Table 5.2 touch rows, substages 1, 2, 3
        assertEquals(List.of("An external source touches the robot", "An external source touches the robot",
                "An external source touches the robot"), texts(a, "activity"));
        JsonNode b = json(run("catalog", "--sensor", "microphone", "--substage", "3", "--format", "json"));
        // 5.2 substage 3 beep, 5.5 the two movie rows
        assertEquals(List.of("5.2", "5.5", "5.5"), texts(b, "table"));
        JsonNode c = json(run("catalog", "--sensor", "tact", "--substage", "2", "--format", "json"));
        assertEquals(List.of("5.2", "5.3", "5.3", "5.3"), texts(c, "table"));
        JsonNode all = json(run("catalog", "--format", "json"));
        assertEquals(67, all.size());
    }

    @Test
    void tableFormatPrintsReadableRowsAndACount() {
        CliRun r = run("catalog", "--ability", "fears");
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().startsWith("Table | Ability"), r.out());
        assertTrue(r.out().contains("Continue exploring"), r.out());
        assertTrue(r.out().trim().endsWith("4 of 67 rows"), r.out());
        assertEquals("", r.err());
    }

    @Test
    void emptyResultIsNotAnError() throws IOException {
        assertEquals(0, json(run("catalog", "--ability", "track objects", "--substage", "6", "--format", "json")).size());
    }

    @Test
    void substageNineExitsTwoWithAClearMessage() {
        CliRun r = run("catalog", "--substage", "9");
        assertEquals(2, r.exit());
        assertEquals("conaim: --substage: must be a sensorimotor substage in 1..6, got 9", r.err().trim());
        assertEquals("", r.out());
    }

    @Test
    void unknownAbilitySensorOrFormatExitsTwo() {
        CliRun a = run("catalog", "--ability", "flying");
        assertEquals(2, a.exit());
        assertTrue(a.err().startsWith("conaim: --ability: unknown ability 'flying'; known abilities: TRACK_OBJECTS"),
                a.err());
        CliRun s = run("catalog", "--sensor", "smell");
        assertEquals(2, s.exit());
        assertTrue(s.err().contains("--sensor: unknown sensor 'smell'") && s.err().contains("Vision"), s.err());
        CliRun f = run("catalog", "--format", "xml");
        assertEquals(2, f.exit());
        assertTrue(f.err().contains("--format") && f.err().contains("'xml'"), f.err());
        CliRun n = run("catalog", "--substage", "two");
        assertEquals(2, n.exit());
        assertTrue(n.err().contains("'two'"), n.err());
    }

    @Test
    void badCatalogFileExitsTwoNamingFilePathFieldAndValue(@TempDir Path dir) throws IOException {
        String text = new String(PiagetCatalog.class.getResourceAsStream(PiagetCatalog.RESOURCE).readAllBytes(),
                java.nio.charset.StandardCharsets.UTF_8);
        // the first row of Table 5.1 is the first "substage": 1 in the file
        Path bad = dir.resolve("bad-catalog.json");
        Files.writeString(bad, text.replaceFirst("\"substage\": 1", "\"substage\": 9"));
        CliRun r = run("catalog", "--catalog", bad.toString());
        assertEquals(2, r.exit());
        assertEquals("conaim: " + bad + ": $.rows[0].substage: field 'substage' must be an integer in 1..6, got 9",
                r.err().trim());
        CliRun missing = run("catalog", "--catalog", dir.resolve("none.json").toString());
        assertEquals(2, missing.exit());
        assertTrue(missing.err().contains("none.json: does not exist"), missing.err());
    }

    @Test
    void writeDocWritesTheGeneratedMarkdown(@TempDir Path dir) throws IOException {
        Path target = dir.resolve("piaget-catalog.md");
        CliRun r = run("catalog", "--update-docs", target.toString());
        assertEquals(0, r.exit(), r.err());
        assertEquals(CatalogMarkdown.render(PiagetCatalog.loadDefault()), Files.readString(target));
        assertTrue(r.out().contains("67 rows"), r.out());

        CliRun withFilter = run("catalog", "--update-docs", target.toString(), "--substage", "2");
        assertEquals(2, withFilter.exit());
        assertTrue(withFilter.err().contains("--update-docs"), withFilter.err());
    }

    @Test
    void markdownFormatWithoutFiltersIsTheDocument() {
        CliRun r = run("catalog", "--format", "markdown");
        assertEquals(0, r.exit(), r.err());
        assertEquals(CatalogMarkdown.render(PiagetCatalog.loadDefault()), r.out());
    }
}
