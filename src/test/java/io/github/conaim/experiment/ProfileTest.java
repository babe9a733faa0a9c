package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.learning.LearnerSemantics;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

class ProfileTest {

    @Test
    void specIsTheDefaultsAndCstThesisChangesOnlyTheLearner() {
        assertEquals(List.of(), Profile.SPEC.config().differences(ExperimentConfig.defaults()));
        assertEquals(List.of("learner: \"CST\" vs \"STANDARD\""),
                Profile.CST_THESIS.config().differences(ExperimentConfig.defaults()));
    }

    @Test
    void calibratedIsTheStudysPick() {
        // the pick of the pre-registered rule, docs/sensitivity.md: training setting t55, test variant p3
        SweepDesign d = SweepDesign.load(Path.of("docs", "study", "design.json"));
        ExperimentConfig pick = d.params(d.settings().get(55), d.tests().get(3));
        assertEquals(List.of(), Profile.CALIBRATED.config().differences(pick));
        assertEquals(LearnerSemantics.CST, pick.learner());
    }

    @Test
    void labelsParseBack() {
        for (Profile p : Profile.values()) {
            assertEquals(p, Profile.parse(p.label()));
            assertEquals(p, Profile.parse(p.name()));
        }
        assertThrows(IllegalArgumentException.class, () -> Profile.parse("best"));
    }
}
