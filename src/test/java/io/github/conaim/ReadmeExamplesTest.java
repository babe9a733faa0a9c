package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** The README's code, as written there, does what the README says. */
class ReadmeExamplesTest {

    @Test
    void theTwoCodeletMindCountsAndDoublesOnTheSimulatedClock() {
        Mind mind = Mind.stepped(100);
        MemoryObject count = mind.createMemoryObject("COUNT", 0);
        MemoryObject twice = mind.createMemoryObject("TWICE", 0);
        mind.insertCodelet(new Codelet() {
            public void accessMemoryObjects() { }
            public void calculateActivation() { }
            public void proc() { count.setI((Integer) count.getI() + 1); }
        }, CyclePhase.PERCEPTION);
        mind.insertCodelet(new Codelet() {
            public void accessMemoryObjects() { }
            public void calculateActivation() { }
            public void proc() { twice.setI(2 * (Integer) count.getI()); }
        }, CyclePhase.BEHAVIOR);
        for (int i = 0; i < 10; i++) mind.step();
        assertEquals(20, twice.getI());
        assertEquals(900L, twice.getTimestamp());
    }

    @Test
    void theAttentionPathwayFindsAWinnerInTheValidationScene() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("validation"));
        Mind mind = Mind.stepped(100);
        AttentionPathway attention = AttentionPathway.install(mind, body, AttentionParameters.DEFAULTS);
        for (int i = 0; i < 50; i++) { mind.step(); body.step(); }
        int winner = attention.winner();
        assertTrue(winner >= 0 && winner < 8, "winner " + winner);
    }

    @Test
    void theReadmeShowsExactlyTheseSnippets() throws IOException {
        String readme = Files.readString(Path.of("README.md"));
        assertTrue(readme.contains("for (int i = 0; i < 10; i++) mind.step();              // deterministic: TWICE is 20"));
        assertTrue(readme.contains("AttentionPathway attention = AttentionPathway.install(mind, body, AttentionParameters.DEFAULTS);"));
        assertTrue(readme.contains("mvn test"));
        assertTrue(readme.contains("scripts/conaim reproduce"));
    }
}
