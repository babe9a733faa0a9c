package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

class HeldOutSeedsTest {

    private static String design(String name, String seeds, String extra) {
        return "{\"name\": \"" + name + "\", \"configurations\": [\"EXP01-sonar\"], \"seeds\": " + seeds
                + ", \"factors\": [{\"name\": \"g\", \"levels\": {\"a\": {\"gamma\": 0.9}, \"b\": {\"gamma\": 0.99}}}], \"design\": {\"type\": \"full\"}" + extra + "}";
    }

    @Test
    void aDesignNamingAHeldOutSeedIsRefusedUnlessItIsAReplication() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SweepDesign.parse(design("mine", "[1, 2, 5909]", ""), "mine.json"));
        assertEquals("mine.json: seed 5909 is held out by design 'study-4-heldout' (docs/studies/4-task/heldout.json);"
                + " a held-out set serves once: choose other seeds, or declare the design a replication"
                + " (\"replication\": true)", e.getMessage());
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> SweepDesign.parse(design("mine", "[104]", ""), "mine.json")).getMessage()
                .contains("seed 104 is held out by design 'confirmatory-study-heldout-attentive'"));
        assertEquals(List.of(1L, 5909L), SweepDesign.parse(design("mine", "[1, 5909]", ", \"replication\": true"),
                "mine.json").seeds());
        assertEquals("mine.json: field 'replication' must be true or false, got \"yes\"",
                assertThrows(IllegalArgumentException.class, () -> SweepDesign.parse(design("mine", "[1]",
                        ", \"replication\": \"yes\""), "mine.json")).getMessage());
        assertEquals(List.of(1L, 2L), SweepDesign.parse(design("mine", "[1, 2]", ""), "mine.json").seeds(),
                "selection seeds are not held out");
    }

    @Test
    void everyRegisteredDesignIsCommittedWithItsSeedsAndLoads() throws IOException {
        for (HeldOutSeeds.Entry e : HeldOutSeeds.committed().designs()) {
            Path f = Path.of(e.file());
            assertTrue(Files.isRegularFile(f), e.file());
            SweepDesign d = SweepDesign.load(f);
            assertEquals(e.name(), d.name(), e.file());
            assertEquals(e.seeds(), d.seeds(), e.file());
        }
    }

    @Test
    void studyFoursHeldOutSeedsAreTheRuleDrawExcludingEverySeedEarlierDesignsNamed() {
        Set<Long> earlier = new HashSet<>();
        for (long s = 1; s <= 10; s++) {
            earlier.add(s);
        }
        earlier.addAll(List.of(21L, 22L));
        for (long s = 101; s <= 110; s++) {
            earlier.add(s);
        }
        for (long s = 201; s <= 216; s++) {
            earlier.add(s);
        }
        List<Long> drawn = HeldOutSeeds.draw(20261224L, 20, 1000, 10000, earlier);
        HeldOutSeeds.Entry four = HeldOutSeeds.committed().designs().stream()
                .filter(e -> e.name().equals("study-4-heldout")).findFirst().orElseThrow();
        assertEquals(drawn, four.seeds());
        assertEquals(20, new HashSet<>(drawn).size());
        assertThrows(IllegalArgumentException.class, () -> HeldOutSeeds.draw(1, 5, 0, 5, Set.of(1L)));
    }
}
