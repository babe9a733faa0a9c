package io.github.conaim.experiment.thesis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Mind;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.validation.ValidationAgent;
import io.github.conaim.learning.StateMode;
import io.github.conaim.piaget.PiagetCatalog;
import io.github.conaim.piaget.design.CourseComparison;
import io.github.conaim.piaget.design.DesignCheck;
import io.github.conaim.piaget.design.DesignRegistry;
import io.github.conaim.piaget.design.ExperimentDesign;
import io.github.conaim.piaget.design.MindGraph;
import io.github.conaim.piaget.design.ThesisDesigns;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The real minds behind the thesis's designs, checked against their temporal courses. */
class ThesisDeploymentsTest {

    @Test
    void theStandardRegistryDeploysTheRealMindsAndEachMatchesItsCourse() {
        PiagetCatalog catalog = PiagetCatalog.loadDefault();
        DesignRegistry registry = ThesisDeployments.registry();
        assertEquals(ThesisDesigns.ids(), registry.ids().subList(0, ThesisDesigns.ids().size()));
        for (ExperimentDesign d : registry.designs()) {
            if (!ThesisDesigns.ids().contains(d.id())) {
                continue; // the Piagetian designs (TOUCH, SOUND, TRACK) deploy their declared structure
            }
            assertFalse(d.isDeclaredStructure(), d.id());
            assertTrue(d.deployment().description().startsWith(d.id().equals(ThesisDesigns.VALIDATION)
                    ? "io.github.conaim.experiment.validation.ValidationAgent" : "io.github.conaim.agent.LearningAgent"), d.id());
            DesignCheck c = d.check(catalog);
            assertTrue(c.ok(), d.id() + ": " + c.problems());
        }
    }

    @Test
    void theOtherStateModesDifferFromTheCourseByTheOneReadTheyLack() {
        for (Experiment e : Experiment.thesis()) {
            if (!e.attentive()) {
                continue;
            }
            ExperimentDesign d = ThesisDesigns.all().stream().filter(x -> x.id().equals(e.name())).findFirst()
                    .orElseThrow();
            assertEquals(StateMode.SALIENCE_SONAR, ThesisDeployments.designMode(e));
            assertEquals(List.of(), compare(d, e, StateMode.SALIENCE_SONAR), e.name());
            assertEquals(List.of("codelet 'StateDiscretiser' reads [SONAR] in the course but not in the mind"),
                    compare(d, e, StateMode.SALIENCE), e.name());
            assertEquals(List.of("codelet 'StateDiscretiser' reads [SALIENCE_MAP] in the course but not in the mind"),
                    compare(d, e, StateMode.SONAR), e.name());
        }
        assertEquals(StateMode.SONAR, ThesisDeployments.designMode(Experiment.EXP04));
    }

    private static List<String> compare(ExperimentDesign d, Experiment e, StateMode mode) {
        Mind mind = ThesisDeployments.learningMind(e, mode);
        return CourseComparison.compare(d.course(), MindGraph.of(mind)).differences();
    }

    @Test
    void theValidationMindRunsThePathwayAndHoldsTheWheelsAtZero() {
        Mind mind = ThesisDeployments.validationMind();
        for (int k = 0; k < 5; k++) {
            mind.step();
        }
        double[] wheels = (double[]) mind.getRawMemory().getAllMemoryObjects().stream()
                .filter(m -> m.getName().equals(ValidationAgent.WHEELS)).findFirst().orElseThrow().getI();
        assertEquals(0.0, wheels[0]);
        assertEquals(0.0, wheels[1]);
        Object winner = mind.getRawMemory().getAllMemoryObjects().stream()
                .filter(m -> m.getName().equals(ThesisDesigns.WINNER_MO)).findFirst().orElseThrow().getI();
        assertTrue((Integer) winner >= 0, "a winner after 5 cycles in the validation scene: " + winner);
    }
}
