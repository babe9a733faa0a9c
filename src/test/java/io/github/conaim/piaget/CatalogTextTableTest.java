package io.github.conaim.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class CatalogTextTableTest {

    @Test
    void wrapBreaksAtSpacesAndCutsLongWords() {
        assertEquals(List.of("Track", "object", "with the", "look"), CatalogTextTable.wrap("Track object with the look", 8));
        assertEquals(List.of("abcd", "efgh", "ij k"), CatalogTextTable.wrap("abcdefghij k", 4));
        assertEquals(List.of(""), CatalogTextTable.wrap("", 5));
    }

    @Test
    void noLineIsWiderThanTheTableAndEveryWordSurvives() {
        PiagetCatalog catalog = PiagetCatalog.loadDefault();
        String text = CatalogTextTable.render(catalog.entries());
        int width = CatalogTextTable.lineWidth();
        text.lines().forEach(l -> assertTrue(l.length() <= width, l));
        String flat = text.replaceAll("[\\s|+-]+", " ");
        for (CatalogEntry e : catalog.entries()) {
            for (String w : e.expectedResult().split("[\\s-]+")) {
                assertTrue(flat.contains(w), w);
            }
        }
        assertTrue(text.startsWith("Table | Ability"));
    }
}
