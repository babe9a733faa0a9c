package io.github.conaim.piaget.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Mind;
import io.github.conaim.piaget.PiagetCatalog;
import java.util.List;
import org.junit.jupiter.api.Test;

class ExperimentDesignTest {

    private final PiagetCatalog catalog = PiagetCatalog.loadDefault();

    private static final CatalogLink TOUCH_1 = CatalogLink.of("5.2", 1, "An external source touches the robot");

    private static TemporalCourse course() {
        return TemporalCourse.builder()
                .memory("S", ConaimModule.SENSORS)
                .step(CourseStep.of(CyclePhase.SENSING, "get", ConaimModule.SENSORS).devices("Sonar").writes("S"))
                .step(CourseStep.of(CyclePhase.MOTOR, "motor", ConaimModule.ACTUATORS).reads("S").devices("Wheel"))
                .build();
    }

    private static RoboticsEquivalent robotics(List<SensorSubstitution> subs) {
        return new RoboticsEquivalent("floor", List.of(Device.sensor("Sonar", "8 sonars"), Device.actuator("Wheel", "one")),
                subs);
    }

    private static ExperimentDesign.Builder base() {
        return ExperimentDesign.builder("T1").title("t")
                .purpose("p", TOUCH_1)
                .robotics(robotics(List.of(SensorSubstitution.by("Tact (pressure sensors)", "Sonar", "r"))))
                .module(ConaimModule.SENSORS, "r").module(ConaimModule.ACTUATORS, "r")
                .course(course())
                .criterion(EvaluationCriterion.threshold("c", "m", Comparison.GT, 0, "d"));
    }

    @Test
    void aConsistentDesignChecksOkAndDeploysItsDeclaredStructure() {
        ExperimentDesign d = base().build();
        DesignCheck c = d.check(catalog);
        assertTrue(c.ok(), c.problems().toString());
        assertTrue(d.isDeclaredStructure());
        assertEquals(List.of("get", "motor"), d.graph().codelets().stream().map(MindGraph.Node::name).toList());
        assertEquals(d, d.requireValid(catalog));
    }

    @Test
    void buildListsEveryProblemThatNeedsNoCatalog() {
        DesignException e = assertThrows(DesignException.class, () -> ExperimentDesign.builder("9bad")
                .purpose("p", TOUCH_1)
                .robotics(new RoboticsEquivalent("floor",
                        List.of(Device.sensor("Sonar", "s"), Device.actuator("Wheel", "w"), Device.sensor("Laser", "l")),
                        List.of(SensorSubstitution.by("Tact (pressure sensors)", "Wheel", "r"),
                                SensorSubstitution.by("Hearing (microphone)", "Microphone", "r"))))
                .module(ConaimModule.SENSORS, "r").module(ConaimModule.SENSORS, "again")
                .course(TemporalCourse.builder()
                        .memory("S", ConaimModule.SENSORY_MEMORY)
                        .step(CourseStep.of(CyclePhase.SENSING, "get", ConaimModule.SENSORS).devices("Sonar", "Bumper").writes("S"))
                        .step(CourseStep.of(CyclePhase.MOTOR, "motor", ConaimModule.ACTUATORS).reads("S").devices("Wheel"))
                        .build())
                .criterion(EvaluationCriterion.threshold("c", "m", Comparison.GT, 0, "d"))
                .criterion(EvaluationCriterion.threshold("c", "m2", Comparison.GT, 0, "d"))
                .build());
        List<String> p = e.problems();
        assertTrue(p.contains("id must be a letter followed by letters, digits, '_' or '-', got '9bad'"), p.toString());
        assertTrue(p.contains("it needs a title"), p.toString());
        assertTrue(p.contains("step 3 (CONAIM modules): SENSORS is declared twice"), p.toString());
        assertTrue(p.contains("step 4 (temporal course): codelet 'motor' belongs to module ACTUATORS, which step 3 does not declare"),
                p.toString());
        assertTrue(p.contains("step 4 (temporal course): memory 'S' belongs to module SENSORY_MEMORY, which step 3 does not declare"),
                p.toString());
        assertTrue(p.contains("step 2 (robotics equivalent): 'Tact (pressure sensors)' is substituted by 'Wheel', which is an actuator"),
                p.toString());
        assertTrue(p.contains("step 2 (robotics equivalent): 'Hearing (microphone)' is substituted by device 'Microphone',"
                + " which is not declared"), p.toString());
        assertTrue(p.contains("step 4 (temporal course): a step uses device 'Bumper', which step 2 does not declare"), p.toString());
        assertTrue(p.contains("step 2 (robotics equivalent): device 'Laser' is declared but no step uses it"), p.toString());
        assertTrue(p.contains("step 6 (evaluation): criterion 'c' is declared twice"), p.toString());
        assertEquals(10, p.size(), p.toString());
    }

    @Test
    void missingStepsAreNamed() {
        DesignException e = assertThrows(DesignException.class, () -> ExperimentDesign.builder("X").title("t").build());
        assertEquals(List.of("step 1 (purpose) is missing", "step 2 (robotics equivalent) is missing",
                "step 3 (CONAIM modules) declares no module", "step 4 (temporal course) is missing",
                "step 6 (evaluation) declares no criterion"), e.problems());
    }

    @Test
    void aLinkToANonExistentRowIsAStep1Problem() {
        ExperimentDesign d = base().purpose("p", CatalogLink.of("5.2", 1, "The robot is tickled")).build();
        DesignCheck c = d.check(catalog);
        assertFalse(c.ok());
        assertEquals(1, c.problems().size(), c.problems().toString());
        assertTrue(c.problems().get(0).startsWith("step 1 (purpose): Table 5.2 substage 1 'The robot is tickled': no row"),
                c.problems().get(0));
        DesignException e = assertThrows(DesignException.class, () -> d.requireValid(catalog));
        assertTrue(e.getMessage().startsWith("design T1: step 1 (purpose)"), e.getMessage());
    }

    @Test
    void aCatalogSensorWithNoStandInIsAStep2Problem() {
        ExperimentDesign d = base().robotics(robotics(List.of())).build();
        assertEquals(List.of("step 2 (robotics equivalent): Table 5.2 substage 1 'An external source touches the robot'"
                + " needs sensor 'Tact (pressure sensors)'; no device or substitution provides it"), d.check(catalog).problems());
        // leaving it out on purpose, with a reason, is accepted
        ExperimentDesign omitted = base().robotics(robotics(List.of(
                SensorSubstitution.omitted("Tact (pressure sensors)", "a control without touch")))).build();
        assertTrue(omitted.check(catalog).ok());
        // a device named as the catalog sensor provides it directly
        ExperimentDesign direct = ExperimentDesign.builder("T2").title("t").purpose("p", TOUCH_1)
                .robotics(new RoboticsEquivalent("floor", List.of(Device.sensor("Tact (pressure sensors)", "a bumper"),
                        Device.actuator("Wheel", "w")), List.of()))
                .module(ConaimModule.SENSORS, "r").module(ConaimModule.ACTUATORS, "r")
                .course(TemporalCourse.builder().memory("S", ConaimModule.SENSORS)
                        .step(CourseStep.of(CyclePhase.SENSING, "get", ConaimModule.SENSORS)
                                .devices("Tact (pressure sensors)").writes("S"))
                        .step(CourseStep.of(CyclePhase.MOTOR, "motor", ConaimModule.ACTUATORS).reads("S").devices("Wheel"))
                        .build())
                .criterion(EvaluationCriterion.threshold("c", "m", Comparison.GT, 0, "d")).build();
        assertTrue(direct.check(catalog).ok(), direct.check(catalog).problems().toString());
    }

    @Test
    void substitutingASensorNoActivityNeedsIsAProblem() {
        ExperimentDesign d = base().robotics(robotics(List.of(SensorSubstitution.by("Tact (pressure sensors)", "Sonar", "r"),
                SensorSubstitution.by("Vision", "Sonar", "r")))).build();
        assertEquals(List.of("step 2 (robotics equivalent): substitutes 'Vision', which none of its catalog activities needs"),
                d.check(catalog).problems());
    }

    @Test
    void aDeploymentThatDiffersFromTheCourseIsAStep5Problem() {
        ExperimentDesign d = base().build().withDeployment(() -> {
            Mind m = Mind.stepped(100);
            DeclaredCodelet get = new DeclaredCodelet("get", CyclePhase.SENSING, ConaimModule.SENSORS);
            get.addOutput(m.createMemoryObject("S"));
            m.insertCodelet(get, CyclePhase.SENSING);
            return m;
        });
        assertFalse(d.isDeclaredStructure());
        DesignCheck c = d.check(catalog);
        assertEquals(List.of("step 5 (deployment): codelet 'motor' is in the course but not in the mind"), c.problems());
        assertFalse(c.deployment().matches());
    }

    @Test
    void aDeploymentThatThrowsIsReportedNotPropagated() {
        ExperimentDesign d = base().deployment(() -> {
            throw new IllegalStateException("no scene");
        }).build();
        assertEquals(List.of("step 5 (deployment): the deployment failed to build: java.lang.IllegalStateException: no scene"),
                d.check(catalog).problems());
    }

    @Test
    void modulesWithoutANodeAreListedNotRejected() {
        ExperimentDesign d = base().module(ConaimModule.PROCEDURAL_MEMORY, "inside the learner").build();
        assertEquals(List.of(ConaimModule.PROCEDURAL_MEMORY), d.modulesWithoutNode());
        assertTrue(d.check(catalog).ok());
    }
}
