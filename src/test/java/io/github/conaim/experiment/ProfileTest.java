package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.experiment.study.ConfirmatoryAnalysis;
import io.github.conaim.experiment.study.SweepDesign;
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
        assertEquals(LearnerSemantics.CST, pick.learner().semantics());
    }

    /**
     * The confirmatory study's picks (docs/sensitivity-2.md): t4 among the thesis's settings, t7 for
     * the attentional encoders; and the exploratory follow-up's held-out setting.
     */
    @Test
    void thesisAndAttentiveAreTheConfirmatoryStudysPicks() {
        SweepDesign d = SweepDesign.load(Path.of("docs", "study-2", "design.json"));
        ExperimentConfig t4 = d.params(d.settings().get(4), d.tests().get(0));
        ExperimentConfig t7 = d.params(d.settings().get(7), d.tests().get(0));
        assertEquals(List.of(), Profile.THESIS.config().differences(t4));
        assertEquals(List.of(), Profile.ATTENTIVE.config().differences(t7));
        assertEquals(List.of(), ConfirmatoryAnalysis.beyondThesis(t4));
        assertEquals(List.of("gamma 0.99", "rewardNovelty 2.0"), ConfirmatoryAnalysis.beyondThesis(t7));
        SweepDesign h = SweepDesign.load(Path.of("docs", "study-topdown", "heldout-attentive.json"));
        assertEquals(List.of(), Profile.ATTENTIVE_TOP_DOWN.config().differences(h.params(h.settings().get(0),
                h.tests().get(0))));
        assertEquals(List.of(Profile.TASK, Profile.THESIS, Profile.SPEC, Profile.THESIS_CODE), Profile.MAIN_JOB);
    }

    /** Study 4's attentive pick (docs/studies/4-task/selection.md): setting t3, the default profile. */
    @Test
    void taskIsStudyFoursAttentivePickAndTheDefaultWithThePickedModes() {
        SweepDesign d = SweepDesign.load(Path.of("docs", "studies", "4-task", "design.json"));
        assertEquals(java.util.Map.of("progress", "20", "learner", "STANDARD", "attention", "spec"),
                d.settings().get(3).levels());
        assertEquals(List.of(), Profile.TASK.config().differences(d.params(d.settings().get(3), d.tests().get(0))));
        assertEquals(Profile.TASK, Profile.DEFAULT);
        assertEquals(io.github.conaim.learning.StateMode.FOCUS, Profile.TASK.defaultMode(Experiment.EXP02));
        assertEquals(io.github.conaim.learning.StateMode.FOCUS, Profile.TASK.defaultMode(Experiment.EXP06));
        assertEquals(io.github.conaim.learning.StateMode.SONAR_NEAREST, Profile.TASK.defaultMode(Experiment.EXP04));
        assertEquals(io.github.conaim.learning.StateMode.SALIENCE, Profile.SPEC.defaultMode(Experiment.EXP02));
        assertEquals(io.github.conaim.learning.StateMode.SONAR, Profile.THESIS.defaultMode(Experiment.EXP01));
        // the non-attentive pick (t1) is the task profile with CST's learner: what task runs EXP01 and
        // EXP04 with, and the file the docs name
        ExperimentConfig t1 = d.params(d.settings().get(1), d.tests().get(0));
        io.github.conaim.experiment.Configuration exp01 = new io.github.conaim.experiment.Configuration(Experiment.EXP01,
                io.github.conaim.learning.StateMode.SONAR_NEAREST);
        assertEquals(List.of(), Profile.TASK.config(exp01).differences(t1));
        assertEquals(List.of(), Profile.TASK.differences(t1, exp01));
        io.github.conaim.experiment.Configuration exp02 = new io.github.conaim.experiment.Configuration(Experiment.EXP02,
                io.github.conaim.learning.StateMode.FOCUS);
        assertEquals(Profile.TASK.config(), Profile.TASK.config(exp02));
        assertEquals(Profile.THESIS.config(), Profile.THESIS.config(exp01), "one set for every configuration");
        assertEquals(List.of(), ExperimentConfig.load(Path.of("docs", "studies", "4-task", "non-attentive-pick.json"),
                Profile.TASK.config()).differences(t1));
    }

    @Test
    void onlyTheFirstStudysProfilesAreDeprecated() {
        for (Profile p : Profile.values()) {
            boolean old = p == Profile.CST_THESIS || p == Profile.CALIBRATED;
            assertEquals(old, p.deprecation().isPresent(), p.label());
        }
        assertEquals(true, Profile.CALIBRATED.deprecation().orElseThrow().contains("use 'thesis'"));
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
