package io.github.conaim.piaget.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.PiagetCatalog;
import org.junit.jupiter.api.Test;

class CatalogLinkTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void resolvesTheRowIgnoringCaseAndSpacing() {
        CatalogEntry e = CatalogLink.of("5.2", 1, "  an EXTERNAL source   touches the robot ").resolve(catalog);
        assertEquals("Random moves", e.expectedResult());
        assertEquals(1, e.substage());
    }

    @Test
    void aMissingTableIsAnErrorListingTheTables() {
        DesignException e = assertThrows(DesignException.class,
                () -> CatalogLink.of("7.1", 2, "An external source touches the robot").resolve(catalog));
        assertTrue(e.getMessage().contains("no Table 7.1"), e.getMessage());
        assertTrue(e.getMessage().contains("5.1, 5.2, 5.3"), e.getMessage());
    }

    @Test
    void aSubstageWithoutRowsIsAnError() {
        DesignException e = assertThrows(DesignException.class,
                () -> CatalogLink.of("5.2", 6, "An external source touches the robot").resolve(catalog));
        assertTrue(e.getMessage().contains("has no substage-6 rows"), e.getMessage());
    }

    @Test
    void anActivityThatIsNotInTheTableIsAnErrorListingTheRowsThere() {
        DesignException e = assertThrows(DesignException.class,
                () -> CatalogLink.of("5.2", 2, "The robot is tickled").resolve(catalog));
        assertTrue(e.getMessage().contains("no row of Table 5.2 substage 2 matches"), e.getMessage());
        assertTrue(e.getMessage().contains("'An external source emits a beep near the robot'"), e.getMessage());
    }

    @Test
    void anAmbiguousActivityNeedsTheExpectedResult() {
        String activity = "Position robot in front of an object at 25 cm";
        DesignException e = assertThrows(DesignException.class, () -> CatalogLink.of("5.1", 1, activity).resolve(catalog));
        assertTrue(e.getMessage().contains("3 rows of Table 5.1 substage 1 match"), e.getMessage());
        CatalogEntry fast = new CatalogLink("5.1", 1, activity, "Do not follow the object with the look").resolve(catalog);
        assertTrue(fast.comments().toLowerCase().contains("quickly"), fast.comments());
    }

    @Test
    void aLinkNeedsATableAndAnActivity() {
        assertThrows(IllegalArgumentException.class, () -> CatalogLink.of(" ", 1, "x"));
        assertThrows(IllegalArgumentException.class, () -> CatalogLink.of("5.2", 1, ""));
    }
}
