package io.github.conaim.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Each kind of bad catalog file gives an error naming the file, JSON path, field and value. */
class CatalogValidationTest {

    private static final ObjectMapper MAPPER = new ObjectMapper();

    @TempDir
    Path dir;

    /** A valid two-table, two-row catalog. */
    private static ObjectNode valid() {
        ObjectNode root = MAPPER.createObjectNode();
        root.put("source", "test");
        ArrayNode tables = root.putArray("tables");
        tables.addObject().put("table", "5.1").put("heading", "Track objects").put("ability", "Track objects")
                .put("caption", "c1");
        tables.addObject().put("table", "5.2").put("heading", "Search").put("ability", "SEARCH_FOR_TOUCH_AND_SOUND_SOURCE")
                .put("caption", "c2");
        ArrayNode rows = root.putArray("rows");
        ObjectNode r0 = rows.addObject().put("table", "5.1").put("ability", "Track objects").put("substage", 1)
                .put("activity", "a").put("expectedResult", "e").put("comments", "");
        r0.putArray("sensors").add("Vision");
        ObjectNode r1 = rows.addObject().put("table", "5.2").put("ability", "search for touch and sound source")
                .put("substage", 2).put("activity", "b").put("expectedResult", "f").put("comments", "-");
        r1.putArray("sensors").add("Tact (pressure sensors)").add("Vision");
        return root;
    }

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    private CatalogFormatException failure(String name, Consumer<ObjectNode> mutation) throws IOException {
        ObjectNode root = valid();
        mutation.accept(root);
        Path p = write(name, MAPPER.writeValueAsString(root));
        CatalogFormatException e = assertThrows(CatalogFormatException.class, () -> PiagetCatalog.load(p));
        assertTrue(e.getMessage().startsWith(p.toString() + ": "), "names the file: " + e.getMessage());
        assertEquals(p.toString(), e.source());
        return e;
    }

    private static ObjectNode row(ObjectNode root, int i) {
        return (ObjectNode) root.get("rows").get(i);
    }

    private static void assertNames(CatalogFormatException e, String path, String field, String value) {
        assertEquals(path, e.jsonPath(), e.getMessage());
        assertEquals(field, e.field(), e.getMessage());
        assertEquals(value, e.value(), e.getMessage());
        assertTrue(e.getMessage().contains(path) && e.getMessage().contains("'" + field + "'")
                && e.getMessage().contains(value), e.getMessage());
    }

    @Test
    void theValidFixtureLoads() throws IOException {
        Path p = write("ok.json", MAPPER.writeValueAsString(valid()));
        PiagetCatalog c = PiagetCatalog.load(p);
        assertEquals(2, c.entries().size());
        assertEquals(Ability.SEARCH_FOR_TOUCH_AND_SOUND_SOURCE, c.entries().get(1).ability());
        assertEquals(List.of("Tact (pressure sensors)", "Vision"), c.entries().get(1).sensors());
    }

    @Test
    void substageOutsideOneToSix() throws IOException {
        CatalogFormatException e = failure("substage9.json", r -> row(r, 1).put("substage", 9));
        assertNames(e, "$.rows[1].substage", "substage", "9");
        assertTrue(e.getMessage().contains("1..6"), e.getMessage());
        assertNames(failure("substage0.json", r -> row(r, 0).put("substage", 0)), "$.rows[0].substage", "substage", "0");
    }

    @Test
    void substageThatIsNotAnInteger() throws IOException {
        assertNames(failure("s-text.json", r -> row(r, 0).put("substage", "2")), "$.rows[0].substage", "substage", "\"2\"");
        assertNames(failure("s-frac.json", r -> row(r, 0).put("substage", 2.5)), "$.rows[0].substage", "substage", "2.5");
        assertNames(failure("s-missing.json", r -> row(r, 0).remove("substage")),
                "$.rows[0].substage", "substage", "<missing>");
    }

    @Test
    void noSensor() throws IOException {
        assertNames(failure("sensors-empty.json", r -> row(r, 0).putArray("sensors")),
                "$.rows[0].sensors", "sensors", "[]");
        assertNames(failure("sensors-missing.json", r -> row(r, 1).remove("sensors")),
                "$.rows[1].sensors", "sensors", "<missing>");
        assertNames(failure("sensors-blank.json", r -> row(r, 1).putArray("sensors").add("Vision").add(" ")),
                "$.rows[1].sensors[1]", "sensors", "\" \"");
        assertNames(failure("sensors-twice.json", r -> row(r, 1).putArray("sensors").add("Vision").add("vision")),
                "$.rows[1].sensors[1]", "sensors", "\"vision\"");
    }

    @Test
    void unknownAbility() throws IOException {
        CatalogFormatException e = failure("ability.json", r -> row(r, 0).put("ability", "Flying"));
        assertNames(e, "$.rows[0].ability", "ability", "\"Flying\"");
        assertTrue(e.getMessage().contains("TRACK_OBJECTS"), "lists the known abilities: " + e.getMessage());
        assertNames(failure("table-ability.json", r -> ((ObjectNode) r.get("tables").get(1)).put("ability", "x")),
                "$.tables[1].ability", "ability", "\"x\"");
    }

    @Test
    void abilityThatIsNotTheTables() throws IOException {
        CatalogFormatException e = failure("mismatch.json", r -> row(r, 1).put("ability", "fears"));
        assertNames(e, "$.rows[1].ability", "ability", "\"fears\"");
        assertTrue(e.getMessage().contains("5.2"), e.getMessage());
    }

    @Test
    void blankActivityOrExpectedResult() throws IOException {
        assertNames(failure("activity.json", r -> row(r, 1).put("activity", "  ")),
                "$.rows[1].activity", "activity", "\"  \"");
        assertNames(failure("activity-num.json", r -> row(r, 0).put("activity", 3)),
                "$.rows[0].activity", "activity", "3");
        assertNames(failure("expected.json", r -> row(r, 0).put("expectedResult", "")),
                "$.rows[0].expectedResult", "expectedResult", "\"\"");
        assertNames(failure("comments.json", r -> row(r, 0).putNull("comments")),
                "$.rows[0].comments", "comments", "null");
    }

    @Test
    void undeclaredOrDuplicateTable() throws IOException {
        assertNames(failure("table.json", r -> row(r, 0).put("table", "5.99")), "$.rows[0].table", "table", "\"5.99\"");
        assertNames(failure("dup.json", r -> ((ObjectNode) r.get("tables").get(1)).put("table", "5.1")),
                "$.tables[1].table", "table", "\"5.1\"");
    }

    @Test
    void unknownField() throws IOException {
        assertNames(failure("field.json", r -> row(r, 1).put("substge", 2)), "$.rows[1].substge", "substge", "2");
        assertNames(failure("root.json", r -> r.put("extra", true)), "$.extra", "extra", "true");
    }

    @Test
    void missingOrEmptyRows() throws IOException {
        assertNames(failure("norows.json", r -> r.remove("rows")), "$.rows", "rows", "<missing>");
        assertNames(failure("emptyrows.json", r -> r.putArray("rows")), "$.rows", "rows", "[]");
        assertNames(failure("rowtype.json", r -> ((ArrayNode) r.get("rows")).add(7)), "$.rows[2]", "rows", "7");
    }

    @Test
    void invalidJsonNamesTheLine() throws IOException {
        Path p = write("broken.json", "{\n  \"tables\": [\n  ,\n}");
        CatalogFormatException e = assertThrows(CatalogFormatException.class, () -> PiagetCatalog.load(p));
        assertTrue(e.getMessage().startsWith(p + ": is not valid JSON at line 3"), e.getMessage());
        Path dupKey = write("dupkey.json", "{\"rows\": [], \"rows\": []}");
        e = assertThrows(CatalogFormatException.class, () -> PiagetCatalog.load(dupKey));
        assertTrue(e.getMessage().contains("rows"), e.getMessage());
    }

    @Test
    void missingFile() {
        Path p = dir.resolve("nope.json");
        CatalogFormatException e = assertThrows(CatalogFormatException.class, () -> PiagetCatalog.load(p));
        assertEquals(p + ": does not exist", e.getMessage());
    }

    @Test
    void entryConstructorValidatesToo() {
        List<String> vision = List.of("Vision");
        assertThrows(IllegalArgumentException.class,
                () -> new CatalogEntry("5.1", Ability.TRACK_OBJECTS, 7, "a", "e", "", vision));
        assertThrows(IllegalArgumentException.class,
                () -> new CatalogEntry("5.1", Ability.TRACK_OBJECTS, 1, " ", "e", "", vision));
        assertThrows(IllegalArgumentException.class,
                () -> new CatalogEntry("5.1", Ability.TRACK_OBJECTS, 1, "a", "e", "", List.of()));
        assertThrows(IllegalArgumentException.class,
                () -> new CatalogEntry("5.1", Ability.TRACK_OBJECTS, 1, "a", "", "", vision));
    }
}
