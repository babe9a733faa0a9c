package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.study.Job;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ConfigurationTest {

    @Test
    void thereAreFourteenConfigurationsInSpecOrder() {
        List<String> slugs = new ArrayList<>();
        for (Configuration c : Configuration.all()) {
            slugs.add(c.slug());
        }
        // SPEC §7: EXP01/EXP04 sonar only, the attentive four with three modes each: 1 + 3 + 3 + 1 + 3 + 3
        assertEquals(List.of("EXP01-sonar", "EXP02-salience", "EXP02-sonar", "EXP02-salience-sonar",
                "EXP03-salience", "EXP03-sonar", "EXP03-salience-sonar", "EXP04-sonar", "EXP05-salience", "EXP05-sonar",
                "EXP05-salience-sonar", "EXP06-salience", "EXP06-sonar", "EXP06-salience-sonar"), slugs);
        assertEquals("EXP02-salience-sonar", new Configuration(Experiment.EXP02, StateMode.SALIENCE_SONAR).toString());
    }

    @Test
    void aModeTheExperimentDoesNotUseIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Configuration(Experiment.EXP01, StateMode.SALIENCE));
        assertEquals("EXP01 is not run with mode salience; its modes: sonar; the encoders beyond the thesis it can run: sonar-sectors, sonar-nearest", e.getMessage());
    }

    @Test
    void modesParseInTheirCommandLineSpellings() {
        assertEquals(StateMode.SALIENCE, Configuration.parseMode("salience"));
        assertEquals(StateMode.SONAR, Configuration.parseMode(" SONAR "));
        assertEquals(StateMode.SALIENCE_SONAR, Configuration.parseMode("salience-sonar"));
        assertEquals(StateMode.SALIENCE_SONAR, Configuration.parseMode("SALIENCE_SONAR"));
        assertEquals(StateMode.SALIENCE_SONAR, Configuration.parseMode("Salience+Sonar"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Configuration.parseMode("sal"));
        assertEquals("unknown mode 'sal'; known: salience, sonar, salience-sonar (the thesis's), focus, focus-winner-clearance, focus-salience, sonar-sectors, sonar-nearest, salient-clearance (beyond the thesis)", e.getMessage());
    }

    @Test
    void experimentIdsParseAndUnknownOnesAreNamed() {
        assertEquals(Experiment.EXP02, Experiment.parse("EXP02"));
        assertEquals(Experiment.EXP02, Experiment.parse("exp2"));
        assertEquals(Experiment.EXP06, Experiment.parse(" 6 "));
        for (String bad : List.of("EXP07", "0", "EXP", "x", "", "EXP-1")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Experiment.parse(bad));
            assertEquals("unknown experiment '" + bad + "'; known: EXP01..EXP06", e.getMessage());
        }
    }

    @Test
    void experimentsHaveTheScenesAgentsAndActionsOfSpecSection7() {
        for (Experiment e : List.of(Experiment.EXP01, Experiment.EXP02, Experiment.EXP03)) {
            assertEquals("static", e.scene());
            assertEquals(Experiment.EXP01, e.baseline());
        }
        for (Experiment e : List.of(Experiment.EXP04, Experiment.EXP05, Experiment.EXP06)) {
            assertEquals("dynamic", e.scene());
            assertEquals(Experiment.EXP04, e.baseline());
        }
        assertFalse(Experiment.EXP01.attentive());
        assertTrue(Experiment.EXP05.attentive());
        assertEquals(ActionSet.NON_ATTENTIVE, Experiment.EXP04.actions());
        assertEquals(ActionSet.GO_TO_SALIENCE, Experiment.EXP05.actions());
        assertEquals(ActionSet.KEEP_AWAY, Experiment.EXP03.actions());
    }

    @Test
    void aSweepIsSeedMajorAndEachJobHasItsFolder() {
        List<Configuration> two = Configuration.all().subList(0, 2);
        List<Job> jobs = Job.sweep(two, 3, 7);
        assertEquals(List.of("EXP01-sonar/seed-7", "EXP02-salience/seed-7", "EXP01-sonar/seed-8",
                "EXP02-salience/seed-8", "EXP01-sonar/seed-9", "EXP02-salience/seed-9"),
                jobs.stream().map(Job::toString).toList());
        assertEquals(Path.of("out", "EXP02-salience", "seed-7"), jobs.get(1).dir(Path.of("out")));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Job.sweep(two, 0, 1));
        assertEquals("--seeds must be positive, got 0", e.getMessage());
    }
}
