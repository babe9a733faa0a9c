package io.github.conaim.piaget.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.PiagetCatalog;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The TOUCH, SOUND and TRACK designs link the catalog rows of Tables 5.2 and 5.1 and check out. */
class PiagetDesignsTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void theyAreInTheRegistryAfterTheThesisDesigns() {
        List<String> ids = DesignRegistry.declared().ids();
        assertEquals(List.of("TOUCH", "SOUND", "TRACK"), ids.subList(ids.size() - 3, ids.size()));
    }

    @Test
    void everyDesignChecksOut() {
        for (ExperimentDesign d : PiagetDesigns.all()) {
            DesignCheck c = d.check(catalog);
            assertTrue(c.ok(), d.id() + ": " + c.problems());
        }
    }

    @Test
    void trackLinksTheSlowAndTheFastRowsOfSubstageOne() {
        List<CatalogEntry> rows = PiagetDesigns.track().check(catalog).activities();
        assertEquals(List.of("Track object with the look", "Do not follow the object with the look",
                "Track object with the look", "Track object with the look"),
                rows.stream().map(CatalogEntry::expectedResult).toList());
        assertEquals(List.of(1, 1, 2, 3), rows.stream().map(CatalogEntry::substage).toList());
    }

    @Test
    void touchAndSoundLinkSubstagesOneAndTwoOfTable52() {
        List<CatalogEntry> t = PiagetDesigns.touch().check(catalog).activities();
        assertEquals(List.of("Random moves", "5.2"), List.of(t.get(0).expectedResult(), t.get(0).table()));
        assertEquals(2, t.get(1).substage());
        List<CatalogEntry> s = PiagetDesigns.sound().check(catalog).activities();
        assertEquals("Do not identify the sound source", s.get(0).expectedResult());
    }
}
