package io.github.conaim.piaget.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.List;
import org.junit.jupiter.api.Test;

class CourseComparisonTest {

    private static final TemporalCourse COURSE = TemporalCourse.builder()
            .memory("SonarMO", ConaimModule.SENSORS)
            .memory("ActionMO", ConaimModule.WORKING_MEMORY)
            .container("Wheels", ConaimModule.MOTOR_MEMORY)
            .step(CourseStep.of(CyclePhase.SENSING, "get", ConaimModule.SENSORS).writes("SonarMO"))
            .step(CourseStep.of(CyclePhase.LEARNING, "learn", ConaimModule.LEARNER).reads("SonarMO").writes("ActionMO"))
            .step(CourseStep.of(CyclePhase.BEHAVIOR, "fwd", ConaimModule.BEHAVIOURS).reads("ActionMO").writes("Wheels"))
            .step(CourseStep.of(CyclePhase.BEHAVIOR, "stop", ConaimModule.BEHAVIOURS).reads("ActionMO").writes("Wheels"))
            .step(CourseStep.of(CyclePhase.MOTOR, "motor", ConaimModule.ACTUATORS).reads("Wheels"))
            .build();

    /** A hand-wired mind of real (non-declared) codelets, shaped as COURSE unless told otherwise. */
    private static Mind mind(boolean swapBehaviours, boolean extraInput, boolean wheelsAsObject, boolean dropMotor) {
        Mind mind = Mind.stepped(100);
        MemoryObject sonar = mind.createMemoryObject("SonarMO");
        MemoryObject action = mind.createMemoryObject("ActionMO");
        var wheels = wheelsAsObject ? mind.createMemoryObject("Wheels") : mind.createMemoryContainer("Wheels");
        MindGraphTest.Plain get = new MindGraphTest.Plain("get");
        get.addOutput(sonar);
        MindGraphTest.Plain learn = new MindGraphTest.Plain("learn");
        learn.addInput(sonar);
        learn.addOutput(action);
        if (extraInput) {
            learn.addInput(wheels);
        }
        MindGraphTest.Plain fwd = new MindGraphTest.Plain("fwd");
        fwd.addInput(action);
        fwd.addOutput(wheels);
        MindGraphTest.Plain stop = new MindGraphTest.Plain("stop");
        stop.addInput(action);
        stop.addOutput(wheels);
        MindGraphTest.Plain motor = new MindGraphTest.Plain("motor");
        motor.addInput(wheels);
        mind.insertCodelet(get, CyclePhase.SENSING);
        mind.insertCodelet(learn, CyclePhase.LEARNING);
        mind.insertCodelet(swapBehaviours ? stop : fwd, CyclePhase.BEHAVIOR);
        mind.insertCodelet(swapBehaviours ? fwd : stop, CyclePhase.BEHAVIOR);
        if (!dropMotor) {
            mind.insertCodelet(motor, CyclePhase.MOTOR);
        }
        return mind;
    }

    @Test
    void aHandWiredMindOfTheSameShapeMatches() {
        CourseComparison c = CourseComparison.compare(COURSE, MindGraph.of(mind(false, false, false, false)));
        assertTrue(c.matches(), c.differences().toString());
    }

    @Test
    void theDeclaredDeploymentOfACourseMatchesIt() {
        assertTrue(CourseComparison.compare(COURSE, MindGraph.of(new DeclaredDeployment(COURSE, "test").build())).matches());
    }

    @Test
    void eachDifferenceIsNamed() {
        assertEquals(List.of("the mind runs the codelets in the order [get, learn, stop, fwd, motor], the course"
                + " declares [get, learn, fwd, stop, motor]"),
                CourseComparison.compare(COURSE, MindGraph.of(mind(true, false, false, false))).differences());
        assertEquals(List.of("codelet 'learn' reads [Wheels] in the mind but not in the course"),
                CourseComparison.compare(COURSE, MindGraph.of(mind(false, true, false, false))).differences());
        assertEquals(List.of("memory 'Wheels' is a memory object in the mind, the course declares a memory container"),
                CourseComparison.compare(COURSE, MindGraph.of(mind(false, false, true, false))).differences());
        assertEquals(List.of("codelet 'motor' is in the course but not in the mind"),
                CourseComparison.compare(COURSE, MindGraph.of(mind(false, false, false, true))).differences());
    }

    @Test
    void extraAndMissingMemoriesAndCodeletsAndWrongPhases() {
        Mind m = mind(false, false, false, false);
        m.createMemoryObject("Stray");
        DeclaredCodelet late = new DeclaredCodelet("late", CyclePhase.MOTOR, ConaimModule.ACTUATORS);
        m.insertCodelet(late, CyclePhase.MOTOR);
        TemporalCourse other = TemporalCourse.builder()
                .memory("SonarMO", ConaimModule.SENSORS).memory("Missing", ConaimModule.SENSORS)
                .step(CourseStep.of(CyclePhase.SENSING, "get", ConaimModule.SENSORS).writes("SonarMO", "Missing"))
                .step(CourseStep.of(CyclePhase.LEARNING, "late", ConaimModule.ACTUATORS).reads("SonarMO"))
                .build();
        List<String> d = CourseComparison.compare(other, MindGraph.of(m)).differences();
        assertTrue(d.contains("codelet 'learn' is in the mind but not in the course"), d.toString());
        assertTrue(d.contains("memory 'Missing' is in the course but not in the mind"), d.toString());
        assertTrue(d.contains("memory 'Stray' is in the mind but not in the course"), d.toString());
        assertTrue(d.contains("codelet 'late' runs in phase MOTOR in the mind, the course says LEARNING"), d.toString());
        assertTrue(d.contains("codelet 'get' writes [Missing] in the course but not in the mind"), d.toString());
        assertTrue(d.contains("codelet 'late' reads [SonarMO] in the course but not in the mind"), d.toString());
    }

    @Test
    void aNameThatOccursTwiceInTheMindIsADifference() {
        Mind m = mind(false, false, false, false);
        m.insertCodelet(new MindGraphTest.Plain("motor"), CyclePhase.MOTOR);
        List<String> d = CourseComparison.compare(COURSE, MindGraph.of(m)).differences();
        assertTrue(d.contains("codelet name 'motor' occurs 2 times in the mind"), d.toString());
    }
}
