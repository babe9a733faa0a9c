package io.github.conaim.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

/** Queries over the bundled catalog; expected counts are tallied by hand from Tables 5.1-5.11. */
class CatalogQueryTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void bySubstageCountsMatchTheTables() {
        // 1: 5.1 x3, 5.2 x2, 5.3 x1
        assertEquals(6, catalog.bySubstage(1).size());
        // 2: 5.1 x4, 5.2 x2, 5.3 x4, 5.9 x3, 5.10 x3, 5.11 x3
        assertEquals(19, catalog.bySubstage(2).size());
        // 3: 5.1 x5, 5.2 x2, 5.3 x8, 5.5 x3, 5.6, 5.7, 5.10, 5.11
        assertEquals(22, catalog.bySubstage(3).size());
        // 4: 5.4 x6, 5.6 x2, 5.7, 5.8, 5.11
        assertEquals(11, catalog.bySubstage(4).size());
        // 5: 5.4 x2, 5.6, 5.8, 5.11
        assertEquals(5, catalog.bySubstage(5).size());
        // 6: 5.4 x3, 5.6
        assertEquals(4, catalog.bySubstage(6).size());
    }

    @Test
    void byAbilityJoinsBothHandleObjectsTables() {
        assertEquals(24, catalog.byAbility(Ability.HANDLE_OBJECTS).size());
        assertEquals(12, catalog.byAbility(Ability.TRACK_OBJECTS).size());
        assertEquals(4, catalog.byAbility(Ability.FEARS).size());
    }

    @Test
    void bySensorAcceptsNamePartsInAnyCase() {
        // Tact: 5.2 x3, 5.3 x7, 5.5 x1
        assertEquals(11, catalog.bySensor("Tact (pressure sensors)").size());
        assertEquals(11, catalog.bySensor("tact").size());
        assertEquals(11, catalog.bySensor("PRESSURE SENSORS").size());
        // Hearing: 5.2 x3, 5.5 x2
        assertEquals(5, catalog.bySensor("microphone").size());
        assertEquals(5, catalog.bySensor("hearing").size());
        // Battery life: 5.10 x2, 5.11 x3
        assertEquals(5, catalog.bySensor("BATTERY_LIFE").size());
        // Vision: all but the 9 tact-only and 3 hearing-only rows
        assertEquals(55, catalog.bySensor("vision").size());
        assertEquals(0, catalog.bySensor("smell").size());
    }

    @Test
    void filtersCombine() {
        List<CatalogEntry> rows = catalog.find(CatalogQuery.all()
                .ability(Ability.HANDLE_OBJECTS).substage(3).sensor("tact"));
        // Table 5.3, substage 3: "Grab to look", "Hold (but do not catch)", "Transfer objects ..."
        assertEquals(List.of("Grab to look", "Hold (but do not catch)", "Transfer objects from one hand to the other"),
                rows.stream().map(CatalogEntry::expectedResult).collect(Collectors.toList()));

        List<CatalogEntry> s2 = catalog.find(CatalogQuery.all()
                .ability(Ability.SEARCH_FOR_TOUCH_AND_SOUND_SOURCE).substage(2));
        assertEquals(2, s2.size());
        assertTrue(s2.stream().allMatch(e -> e.table().equals("5.2") && e.substage() == 2));

        assertEquals(0, catalog.find(CatalogQuery.all().ability(Ability.TRACK_OBJECTS).substage(4)).size());
        assertEquals(catalog.entries(), catalog.find(CatalogQuery.all()));
    }

    @Test
    void queryRejectsSubstagesOutsideOneToSix() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> CatalogQuery.all().substage(9));
        assertTrue(e.getMessage().contains("1..6") && e.getMessage().contains("9"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> CatalogQuery.all().substage(0));
        assertThrows(IllegalArgumentException.class, () -> catalog.bySubstage(7));
        assertThrows(IllegalArgumentException.class, () -> CatalogQuery.all().sensor(" "));
    }

    @Test
    void queriesAreImmutable() {
        CatalogQuery base = CatalogQuery.all().ability(Ability.TRACK_OBJECTS);
        CatalogQuery narrowed = base.substage(1);
        assertEquals(Optional.empty(), base.sensor());
        assertTrue(base.substage().isEmpty());
        assertEquals(1, narrowed.substage().getAsInt());
        assertEquals(12, catalog.find(base).size());
        assertEquals(3, catalog.find(narrowed).size());
    }

    @Test
    void findSensorResolvesToTheCatalogName() {
        assertEquals(Optional.of("Tact (pressure sensors)"), catalog.findSensor("TACT"));
        assertEquals(Optional.of("Hearing (microphone)"), catalog.findSensor("Microphone"));
        assertEquals(Optional.of("Battery life"), catalog.findSensor("battery-life"));
        assertEquals(Optional.empty(), catalog.findSensor("sonar"));
    }

    @Test
    void entriesAndListsCannotBeModified() {
        assertThrows(UnsupportedOperationException.class, () -> catalog.entries().clear());
        assertThrows(UnsupportedOperationException.class, () -> catalog.entries().get(0).sensors().add("x"));
        assertThrows(UnsupportedOperationException.class, () -> catalog.bySubstage(1).clear());
    }
}
