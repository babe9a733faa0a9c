package io.github.conaim.piaget.design;

import io.github.conaim.app.designdoc.MethodologyDoc;


import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.piaget.PiagetCatalog;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The example of docs/methodology.md, compiled and checked, so that the document's code works. */
class MethodologyExampleTest {

    // --8<-- [start:example]
    static ExperimentDesign touchSubstage1() {
        TemporalCourse course = TemporalCourse.builder()
                .memory("BumperMO", ConaimModule.SENSORS)
                .memory("WheelsMO", ConaimModule.MOTOR_MEMORY)
                .step(CourseStep.of(CyclePhase.SENSING, "Get Bumper Codelet", ConaimModule.SENSORS)
                        .devices("Bumper ring").writes("BumperMO"))
                .step(CourseStep.of(CyclePhase.BEHAVIOR, "Random Move Codelet", ConaimModule.BEHAVIOURS)
                        .reads("BumperMO").writes("WheelsMO").note("a reflex: random wheel speeds when touched"))
                .step(CourseStep.of(CyclePhase.MOTOR, "Motor Codelet", ConaimModule.ACTUATORS)
                        .reads("WheelsMO").devices("Left wheel", "Right wheel"))
                .build();
        return ExperimentDesign.builder("TOUCH1")
                .title("Touched, the robot moves at random (Table 5.2, substage 1)")
                .purpose("Substage 1 baseline: a touch triggers random moves, no orienting.",
                        CatalogLink.of("5.2", 1, "An external source touches the robot"))
                .robotics(new RoboticsEquivalent("an open floor; a probe touches the robot on both sides",
                        List.of(Device.sensor("Bumper ring", "contact segments around the body"),
                                Device.actuator("Left wheel", "rad/s"), Device.actuator("Right wheel", "rad/s")),
                        List.of(SensorSubstitution.by("Tact (pressure sensors)", "Bumper ring",
                                "contact switches are the pressure sensors"))))
                .module(ConaimModule.SENSORS, "the bumper ring")
                .module(ConaimModule.BEHAVIOURS, "a random reflex")
                .module(ConaimModule.MOTOR_MEMORY, "the wheel command")
                .module(ConaimModule.ACTUATORS, "the wheels")
                .course(course) // no deployment given: the declared structure of the course is used
                .criterion(EvaluationCriterion.threshold("no orienting", "touch.headingError.meanDeg",
                        Comparison.GE, 60, "a random agent's mean |heading error| is 90 degrees"))
                .build();
    }
    // --8<-- [end:example]

    @Test
    void theExampleIsAValidDesign() {
        ExperimentDesign d = touchSubstage1();
        DesignCheck c = d.check(PiagetCatalog.loadDefault());
        assertTrue(c.ok(), c.problems().toString());
        assertEquals("Random moves", c.activities().get(0).expectedResult());
        assertTrue(d.evaluate(Map.of("touch.headingError.meanDeg", 88.0)).passed());
        assertTrue(!d.evaluate(Map.of("touch.headingError.meanDeg", 12.0)).passed());
        DesignRegistry r = DesignRegistry.declared().withDesign(d);
        assertEquals("TOUCH1", r.get("touch1").id());
    }

    @Test
    void theDocumentShowsThisExampleVerbatim() throws IOException {
        String src = Files.readString(Path.of("src/test/java/io/github/conaim/piaget/design/MethodologyExampleTest.java"));
        String example = src.substring(src.indexOf("// --8<-- [start:example]\n") + 27, src.indexOf("    // --8<-- [end:example]"));
        String doc = Files.readString(Path.of(MethodologyDoc.DOC_PATH));
        String unindented = example.lines().map(l -> l.startsWith("    ") ? l.substring(4) : l)
                .reduce("", (a, b) -> a + b + "\n");
        assertTrue(doc.contains(unindented), "docs/methodology.md must contain the example of " 
                + "MethodologyExampleTest verbatim (unindented by 4)");
    }
}
