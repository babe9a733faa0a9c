package io.github.conaim.piaget.design;

import static io.github.conaim.core.CyclePhase.ATTENTION;
import static io.github.conaim.core.CyclePhase.PERCEPTION;
import static io.github.conaim.core.CyclePhase.SENSING;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class TemporalCourseTest {

    private static CourseStep step(io.github.conaim.core.CyclePhase p, String name) {
        return CourseStep.of(p, name, ConaimModule.SENSORS);
    }

    @Test
    void aConsistentCourseKeepsItsOrderAndGroupsByPhase() {
        TemporalCourse c = TemporalCourse.builder()
                .memory("A", ConaimModule.SENSORS).memory("B", ConaimModule.FEATURE_MAPS).given("W", ConaimModule.FEATURE_WEIGHTS)
                .step(step(SENSING, "s").writes("A"))
                .step(step(PERCEPTION, "p").reads("A", "W").writes("B"))
                .step(step(PERCEPTION, "q").reads("B"))
                .build();
        assertEquals(List.of("s", "p", "q"), c.codelets());
        assertEquals(List.of(SENSING, PERCEPTION), List.copyOf(c.byPhase().keySet()));
        assertEquals(2, c.byPhase().get(PERCEPTION).size());
        assertEquals("p reads A, W, writes B", c.step("p").orElseThrow().sentence());
        assertEquals("q reads B, writes nothing", c.step("q").orElseThrow().sentence());
    }

    @Test
    void readingAValueALaterStepWritesIsAllowed() {
        // the salience map codelet reads the attentional map decision making writes after it
        TemporalCourse c = TemporalCourse.builder()
                .memory("L", ConaimModule.SALIENCE_MAP).memory("M", ConaimModule.ATTENTIONAL_MAP)
                .step(step(ATTENTION, "salience").reads("M").writes("L"))
                .step(step(ATTENTION, "decision").reads("L").writes("M"))
                .build();
        assertEquals(2, c.steps().size());
    }

    @Test
    void everyInconsistencyIsListed() {
        DesignException e = assertThrows(DesignException.class, () -> TemporalCourse.builder()
                .memory("A", ConaimModule.SENSORS)
                .memory("A", ConaimModule.SENSORS)
                .memory("unused", ConaimModule.SENSORS)
                .given("G", ConaimModule.FEATURE_WEIGHTS)
                .memory("R", ConaimModule.SENSORS)
                .step(step(PERCEPTION, "x").writes("A", "G"))
                .step(step(SENSING, "y").reads("R", "ghost", "A", "A"))
                .step(step(SENSING, "x").devices("d", "d"))
                .build());
        List<String> p = e.problems();
        assertTrue(p.contains("memory 'A' is declared twice"), p.toString());
        assertTrue(p.contains("codelet 'x' appears in two steps"), p.toString());
        assertTrue(p.contains("codelet 'y' is in phase SENSING after a step in phase PERCEPTION; list the steps in cycle order"),
                p.toString());
        assertTrue(p.contains("codelet 'y' reads 'ghost', which is not a declared memory"), p.toString());
        assertTrue(p.contains("codelet 'y' reads 'A' twice"), p.toString());
        assertTrue(p.contains("codelet 'x' names device 'd' twice"), p.toString());
        assertTrue(p.contains("memory 'unused' is declared but no step reads or writes it"), p.toString());
        assertTrue(p.contains("memory 'G' is declared given but a codelet writes it"), p.toString());
        assertTrue(p.contains("memory 'R' is read but no codelet writes it; declare it given if it is set at deployment"),
                p.toString());
        assertEquals(9, p.size(), p.toString());
        assertTrue(e.getMessage().startsWith("temporal course: 9 problems:"), e.getMessage());
    }

    @Test
    void aCourseNeedsSteps() {
        DesignException e = assertThrows(DesignException.class, () -> TemporalCourse.builder().build());
        assertEquals(List.of("it has no steps"), e.problems());
    }
}
