package io.github.conaim.piaget.design;

import io.github.conaim.experiment.thesis.ThesisDeployments;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.piaget.PiagetCatalog;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class DesignRegistryTest {

    @Test
    void findsDesignsIgnoringCaseAndNamesTheKnownOnesOtherwise() {
        DesignRegistry r = DesignRegistry.declared();
        assertEquals("EXP02", r.get("exp02").id());
        assertEquals("VALIDATION", r.get(" Validation ").id());
        DesignException e = assertThrows(DesignException.class, () -> r.get("EXP07"));
        assertEquals("unknown design 'EXP07'; known designs: VALIDATION, EXP01, EXP02, EXP03, EXP04, EXP05, EXP06, TOUCH, SOUND, TRACK",
                e.getMessage());
    }

    @Test
    void standardHasTheDeclaredDesigns() {
        assertEquals(DesignRegistry.declared().ids(), ThesisDeployments.registry().ids());
    }

    @Test
    void aDeploymentSwappedInIsTheOneCheckedAndTheOthersStay() {
        Deployment shape = new DeclaredDeployment(ThesisDesigns.exp02().course(), "a stand-in for the real wiring");
        Deployment real = shape::build; // not a DeclaredDeployment: counts as real wiring
        DesignRegistry r = DesignRegistry.declared().withDeployment("exp02", real);
        assertSame(real, r.get("EXP02").deployment());
        assertTrue(r.get("EXP03").isDeclaredStructure());
        assertFalse(r.get("EXP02").isDeclaredStructure());
        assertTrue(DesignRegistry.declared().get("EXP02").isDeclaredStructure(), "registries are immutable");
        assertTrue(r.get("EXP02").check(PiagetCatalog.loadDefault()).ok());
        // a wiring of the wrong shape is caught by the course check
        DesignRegistry wrong = DesignRegistry.declared().withDeployment("EXP02", ThesisDesigns.exp03().deployment());
        List<String> problems = wrong.get("EXP02").check(PiagetCatalog.loadDefault()).problems();
        assertTrue(problems.contains("step 5 (deployment): codelet 'ROTATE_TOWARDS_WINNER' is in the course but"
                + " not in the mind"), problems.toString());
        assertTrue(problems.contains("step 5 (deployment): codelet 'ROTATE_AWAY_FROM_WINNER' is in the mind but"
                + " not in the course"), problems.toString());
    }

    @Test
    void providersSupplyDeploymentsAndMayNotClash() {
        Deployment d = ThesisDesigns.exp01().deployment();
        DeploymentProvider p1 = () -> Map.of("EXP01", d);
        DeploymentProvider p2 = () -> Map.of("exp01", d);
        DesignRegistry r = DesignRegistry.declared().withProviders(List.of(p1));
        assertSame(d, r.get("EXP01").deployment());
        DesignException clash = assertThrows(DesignException.class,
                () -> DesignRegistry.declared().withProviders(List.of(p1, p2)));
        assertTrue(clash.getMessage().startsWith("design EXP01 has deployments from two providers"), clash.getMessage());
        DeploymentProvider unknown = () -> Map.of("EXP99", d);
        assertThrows(DesignException.class, () -> DesignRegistry.declared().withProviders(List.of(unknown)));
    }

    @Test
    void withDesignAddsOrReplaces() {
        ExperimentDesign touch = MethodologyExampleTest.touchSubstage1();
        DesignRegistry r = DesignRegistry.declared().withDesign(touch);
        assertEquals("TOUCH1", r.ids().get(r.ids().size() - 1));
        assertFalse(DesignRegistry.declared().find("TOUCH1").isPresent());
        DesignRegistry replaced = DesignRegistry.declared().withDesign(ThesisDesigns.exp02().withDeployment(
                ThesisDesigns.exp02().deployment()));
        assertEquals(DesignRegistry.declared().ids().size(), replaced.ids().size());
    }
}
