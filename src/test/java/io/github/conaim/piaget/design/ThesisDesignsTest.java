package io.github.conaim.piaget.design;

import static io.github.conaim.piaget.design.ThesisDesigns.*;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Mind;
import io.github.conaim.piaget.Ability;
import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.PiagetCatalog;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

class ThesisDesignsTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    @Test
    void theSevenDesignsAreDeclaredInOrder() {
        assertEquals(List.of("VALIDATION", "EXP01", "EXP02", "EXP03", "EXP04", "EXP05", "EXP06"), ThesisDesigns.ids());
    }

    @Test
    void everyDesignValidatesAgainstTheCatalogAndItsBuiltMind() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            DesignCheck c = d.check(catalog);
            assertTrue(c.ok(), d.id() + ": " + c.problems());
            assertTrue(c.deployment().matches(), d.id());
            assertTrue(d.isDeclaredStructure(), d.id());
        }
    }

    @Test
    void everyDesignLinksToTheTwoSubstage2RowsOfTable72() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            List<CatalogEntry> rows = d.check(catalog).activities();
            assertEquals(2, rows.size(), d.id());
            for (CatalogEntry e : rows) {
                assertEquals("5.2", e.table());
                assertEquals(2, e.substage());
                assertEquals(Ability.SEARCH_FOR_TOUCH_AND_SOUND_SOURCE, e.ability());
            }
            assertEquals(Set.of("Tact (pressure sensors)", "Hearing (microphone)"),
                    rows.stream().flatMap(e -> e.sensors().stream()).collect(Collectors.toSet()), d.id());
        }
    }

    @Test
    void touchIsStoodInForBySonarAndHearingByLaserAsSection72Says() {
        ExperimentDesign d = exp02();
        assertEquals("Sonar", d.robotics().substitutionFor(TACT).orElseThrow().device());
        assertEquals("Laser", d.robotics().substitutionFor(HEARING).orElseThrow().device());
        // the non-attentive control uses no laser, and says so instead of silently dropping hearing
        assertTrue(exp01().robotics().substitutionFor(HEARING).orElseThrow().standIn().isEmpty());
        assertTrue(exp01().robotics().device("Laser").isEmpty());
    }

    @Test
    void learningGraphHasTheCodeletsAndMemoriesOfFigure72() {
        MindGraph g = exp02().graph();
        // the thesis's Learner Codelet is two codelets: the state (eq. 7.1) from both inputs, then Q-learning
        assertEquals(List.of(SALIENCE_MAP_MO, SONAR_MO), g.inputsOf(STATE_DISCRETISER));
        assertEquals(List.of(STATE_MO), g.outputsOf(STATE_DISCRETISER));
        assertEquals(List.of(STATE_MO), g.inputsOf(LEARNER_CODELET));
        assertEquals(List.of(ACTION_LIST_MO), g.outputsOf(LEARNER_CODELET));
        assertEquals(List.of(WHEELS_CONTAINER), g.inputsOf(MOTOR_CODELET));
        assertEquals(MindGraph.NodeKind.MEMORY_CONTAINER, g.node(WHEELS_CONTAINER).orElseThrow().kind());
        // three behaviours write the container; the rotate one needs this cycle's winner and the pose (Fig. 7.4)
        long writers = g.edges().stream().filter(e -> e.to().equals(WHEELS_CONTAINER)).count();
        assertEquals(3, writers);
        assertEquals(List.of(ACTION_LIST_MO, WINNER_MO, GROUND_T_MO), g.inputsOf(ROTATE_TOWARDS));
        // Fig. 7.2 = Fig. 6.7 + ground truth (read first) + state, learner and behaviours; the motor reads the container
        assertEquals(List.of(GROUND_TRUTH, GET_SONAR, GET_LASER, SONAR_BUFFER, LASER_BUFFER, DIRECTION_FM, DISTANCE_FM,
                COMBINED_FM, SALIENCE, DECISION, STATE_DISCRETISER, LEARNER_CODELET, MOVE_FORWARD, ROTATE_TOWARDS,
                DO_NOTHING, MOTOR_CODELET), g.codelets().stream().map(MindGraph.Node::name).toList());
        assertEquals(List.of(SALIENCE_MAP_MO), g.inputsOf(DECISION));
        assertEquals(List.of(ATTENTIONAL_MAP_MO, WINNERS_MO, WINNER_MO), g.outputsOf(DECISION));
        assertEquals(List.of(COMBINED_FM_MO, ATTENTIONAL_MAP_MO), g.inputsOf(SALIENCE));
    }

    @Test
    void validationGraphIsFigure67WithoutLearnerAndWithFixedWheelSpeeds() {
        MindGraph g = validation().graph();
        Set<String> names = g.codelets().stream().map(MindGraph.Node::name).collect(Collectors.toSet());
        assertFalse(names.contains(LEARNER_CODELET));
        assertFalse(names.contains(STATE_DISCRETISER));
        assertFalse(names.contains(GROUND_TRUTH));
        // 2 sensor readers, 2 buffers, 2 feature maps, combined, salience, decision making, motor
        assertEquals(10, g.codelets().size());
        assertEquals(List.of(WHEELS_MO), g.inputsOf(VALIDATION_MOTOR));
        assertTrue(validation().course().memory(WHEELS_MO).orElseThrow().given());
        assertTrue(g.node(WHEELS_CONTAINER).isEmpty());
    }

    @Test
    void exp03RotatesAwayAndExp01HasFourFixedBehaviours() {
        Set<String> exp03 = exp03().course().codelets().stream().collect(Collectors.toSet());
        assertTrue(exp03.contains(ROTATE_AWAY));
        assertFalse(exp03.contains(ROTATE_TOWARDS));
        List<String> behaviours = exp01().course().steps().stream().filter(s -> s.phase() == CyclePhase.BEHAVIOR)
                .map(CourseStep::codelet).toList();
        assertEquals(List.of(MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, DO_NOTHING), behaviours);
        assertEquals(List.of(SONAR_MO), exp01().graph().inputsOf(STATE_DISCRETISER));
        assertEquals(List.of(STATE_MO), exp01().graph().inputsOf(LEARNER_CODELET));
    }

    @Test
    void everyStepNamesItsThesisCounterpartOrSaysWhatItRefines() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            for (CourseStep s : d.course().steps()) {
                boolean behaviour = s.phase() == CyclePhase.BEHAVIOR;
                assertTrue(behaviour || s.note().startsWith("Fig. 6.7: ") || s.note().startsWith("Fig. 7.2: ")
                        || s.note().startsWith("part of the thesis's "), d.id() + " " + s.codelet() + ": " + s.note());
            }
        }
    }

    @Test
    void declaredMindRunsEveryCodeletOncePerCycleInCourseOrder() {
        Mind mind = exp05().deployment().build();
        for (int i = 0; i < 3; i++) {
            mind.step();
        }
        assertEquals(300L, mind.getClock().millis());
        List<String> order = mind.getSteppedOrder().stream().map(c -> c.getName()).toList();
        assertEquals(exp05().course().codelets(), order);
        mind.getSteppedOrder().forEach(c -> assertEquals(3L, ((DeclaredCodelet) c).getRunCount(), c.getName()));
    }

    @Test
    void attentiveCriteriaAgreeWithTheThesisFigures() {
        // the thesis's own test counts (§7.5) must pass the criteria declared from them
        Evaluation e = exp02().evaluate(java.util.Map.ofEntries(
                java.util.Map.entry("train.reward.lastWindow.SALIENCE", 500.0),
                java.util.Map.entry("train.reward.firstWindow.SALIENCE", 100.0),
                java.util.Map.entry("train.reward.lastWindow.SONAR", 400.0),
                java.util.Map.entry("train.reward.firstWindow.SONAR", 100.0),
                java.util.Map.entry("train.reward.lastWindow.SALIENCE_SONAR", 300.0),
                java.util.Map.entry("train.reward.firstWindow.SALIENCE_SONAR", 100.0),
                java.util.Map.entry("test.actions.ROTATE_TOWARDS_WINNER.SALIENCE", 1692.66),
                java.util.Map.entry("test.actions.ROTATE_TOWARDS_WINNER.SONAR", 692.66),
                java.util.Map.entry("test.actions.ROTATE_TOWARDS_WINNER.SALIENCE_SONAR", 365.0),
                java.util.Map.entry("test.actions.TURNS.NON_ATTENTIVE", 261.66),
                java.util.Map.entry("state.inputReduction.SALIENCE", 1 - 8.0 / 188)));
        assertTrue(e.passed(), e.results().toString());
        assertEquals(3 + 3 + 1, e.results().size()); // learning per mode, three comparisons, the reduction
    }
}
