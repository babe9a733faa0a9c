package io.github.conaim.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

/**
 * Completeness and content of the bundled catalog against the thesis's Tables 5.1-5.11. Every
 * expected value below was counted or read by hand from the thesis text (Chapter 5), not from the
 * catalog file.
 */
class PiagetCatalogTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void everyTableHasTheRowCountOfTheThesis() {
        Map<String, Integer> expected = new LinkedHashMap<>();
        expected.put("5.1", 12);
        expected.put("5.2", 6);
        expected.put("5.3", 13);
        expected.put("5.4", 11);
        expected.put("5.5", 3);
        expected.put("5.6", 5);
        expected.put("5.7", 2);
        expected.put("5.8", 2);
        expected.put("5.9", 3);
        expected.put("5.10", 4);
        expected.put("5.11", 6);
        assertEquals(expected, catalog.rowCounts());
        assertEquals(67, catalog.entries().size());
    }

    @Test
    void substageColumnOfEveryTableIsInTheThesisOrder() {
        Map<String, List<Integer>> expected = new LinkedHashMap<>();
        expected.put("5.1", List.of(1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 3));
        expected.put("5.2", List.of(1, 1, 2, 2, 3, 3));
        expected.put("5.3", List.of(1, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3));
        expected.put("5.4", List.of(4, 4, 4, 4, 4, 4, 5, 5, 6, 6, 6));
        expected.put("5.5", List.of(3, 3, 3));
        expected.put("5.6", List.of(3, 4, 4, 5, 6));
        expected.put("5.7", List.of(3, 4));
        expected.put("5.8", List.of(4, 5));
        expected.put("5.9", List.of(2, 2, 2));
        expected.put("5.10", List.of(2, 2, 2, 3));
        expected.put("5.11", List.of(2, 2, 2, 3, 4, 5));
        for (Map.Entry<String, List<Integer>> e : expected.entrySet()) {
            List<Integer> actual = catalog.rowsOf(e.getKey()).stream().map(CatalogEntry::substage)
                    .collect(Collectors.toList());
            assertEquals(e.getValue(), actual, "substages of table " + e.getKey());
        }
    }

    @Test
    void eachTableMapsToItsAbility() {
        Map<String, Ability> expected = new LinkedHashMap<>();
        expected.put("5.1", Ability.TRACK_OBJECTS);
        expected.put("5.2", Ability.SEARCH_FOR_TOUCH_AND_SOUND_SOURCE);
        expected.put("5.3", Ability.HANDLE_OBJECTS);
        expected.put("5.4", Ability.HANDLE_OBJECTS);
        expected.put("5.5", Ability.INTER_MODAL_PERCEPTION);
        expected.put("5.6", Ability.OBJECT_PERMANENCE);
        expected.put("5.7", Ability.CONSTANCY_OF_FORM);
        expected.put("5.8", Ability.CONSTANCY_OF_GREATNESS);
        expected.put("5.9", Ability.INDIRECT_LEARNING);
        expected.put("5.10", Ability.FEARS);
        expected.put("5.11", Ability.OBJECT_MODIFICATION);
        Map<String, Ability> actual = new LinkedHashMap<>();
        catalog.tables().forEach(t -> actual.put(t.table(), t.ability()));
        assertEquals(expected, actual);
        for (CatalogEntry e : catalog.entries()) {
            assertEquals(expected.get(e.table()), e.ability(), e.toString());
        }
        assertEquals(List.of(Ability.values()), catalog.abilities(), "all ten abilities, in table order");
    }

    @Test
    void headingsKeepTheThesisWording() {
        assertEquals("Perceptual constancy - Constancy of form", catalog.table("5.7").orElseThrow().heading());
        assertEquals("Inherent and Non-Inherent Fears and their Modification throughout Time",
                catalog.table("5.10").orElseThrow().heading());
        assertEquals("Experiments related to the ability of learning how to handle objects - part 2",
                catalog.table("5.4").orElseThrow().caption());
    }

    @Test
    void sensorsAreTheFourOfTheThesis() {
        assertEquals(List.of("Vision", "Tact (pressure sensors)", "Hearing (microphone)", "Battery life"),
                catalog.sensors());
    }

    @Test
    void trackObjectsRowsCarryTheTableDistancesAndSpeeds() {
        List<CatalogEntry> rows = catalog.rowsOf("5.1");
        assertEquals("Position robot in front of an object at 25 cm", rows.get(0).activity());
        assertEquals("Do not follow the object with the look", rows.get(2).expectedResult());
        assertTrue(rows.get(2).comments().contains("moving quickly"));
        assertTrue(rows.get(1).comments().contains("moving slowly"));
        assertEquals("Position robot in front of an object at 80 cm", rows.get(3).activity());
        assertTrue(rows.get(3).comments().contains("moving at medium speed"));
        assertEquals("Position robot next to an object at 60 cm", rows.get(4).activity());
        assertEquals("Position robot in front of an object at 1.5m", rows.get(7).activity());
        assertTrue(rows.get(7).comments().contains("Visual acuity: 20/20"));
    }

    @Test
    void searchForTouchAndSoundRowsAlternateTouchAndBeep() {
        List<CatalogEntry> rows = catalog.rowsOf("5.2");
        for (int i = 0; i < rows.size(); i++) {
            CatalogEntry e = rows.get(i);
            if (i % 2 == 0) {
                assertEquals("An external source touches the robot", e.activity());
                assertEquals(List.of("Tact (pressure sensors)"), e.sensors());
            } else {
                assertEquals("An external source emits a beep near the robot", e.activity());
                assertEquals(List.of("Hearing (microphone)"), e.sensors());
            }
        }
        assertEquals("Random moves", rows.get(0).expectedResult());
        assertEquals("Do not identify the sound source", rows.get(1).expectedResult());
    }

    @Test
    void rowsWithTwoSensorsAreTheOnesTheThesisJoinsWithAnd() {
        // Thesis: "Tact (pressure sensors) and vision" (5.3 x2), "Hearing (microphone) and vision"
        // (5.5 x2), "Vision and Battery life" (5.10 x2, 5.11 x3).
        Map<String, Long> twoSensorRows = catalog.entries().stream().filter(e -> e.sensors().size() == 2)
                .collect(Collectors.groupingBy(CatalogEntry::table, LinkedHashMap::new, Collectors.counting()));
        assertEquals(Map.of("5.3", 2L, "5.5", 2L, "5.10", 2L, "5.11", 3L), twoSensorRows);
        assertTrue(catalog.entries().stream().allMatch(e -> e.sensors().size() <= 2));
    }

    @Test
    void everyRowIsValid() {
        for (CatalogEntry e : catalog.entries()) {
            assertTrue(e.substage() >= 1 && e.substage() <= 6, e.toString());
            assertFalse(e.sensors().isEmpty(), e.toString());
            assertFalse(e.activity().isBlank(), e.toString());
            assertFalse(e.expectedResult().isBlank(), e.toString());
        }
    }
}
