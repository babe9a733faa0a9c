package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.study.ConfirmatoryAnalysis;
import io.github.conaim.experiment.study.SweepDesign;
import io.github.conaim.learning.StandardOptions;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The learner's factors beyond the thesis as fields of config.json and of sweep designs. */
class LearnerFactorsConfigTest {

    private static final List<String> NAMES = List.of("rewardProgress", "qInit", "explorationBonus", "doubleQ");

    private static String error(String json) {
        return assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.parse(json, "p.json")).getMessage();
    }

    @Test
    void theDefaultsAreOffAndNotWritten() {
        ExperimentConfig d = ExperimentConfig.defaults();
        assertEquals(0.0, d.rewards().progress());
        assertEquals(StandardOptions.DEFAULTS, d.learner().standard());
        String json = d.toJson();
        for (String n : NAMES) {
            assertFalse(json.contains("\"" + n + "\""), n + " in " + json);
        }
        assertEquals(List.of(), ConfirmatoryAnalysis.learnerBeyondThesis(d));
        for (Profile p : Profile.values()) {
            assertEquals(p == Profile.TASK ? List.of("rewardProgress 20.0") : List.of(),
                    ConfirmatoryAnalysis.learnerBeyondThesis(p.config()), p.name());
        }
    }

    @Test
    void theFieldsReadIntoTheRecordsAndBackInTheirOrder() {
        ExperimentConfig c = ExperimentConfig.parse(
                "{\"rewardProgress\": 2.5, \"qInit\": 1.5, \"explorationBonus\": 0.3, \"doubleQ\": true}", "p.json");
        assertEquals(2.5, c.rewards().progress());
        assertEquals(new StandardOptions(1.5, 0.3, true), c.learner().standard());
        assertEquals(c, ExperimentConfig.parse(c.toJson(), "back"));
        String json = c.toJson();
        int last = json.indexOf("\"windowSize\"");
        for (String n : NAMES) {
            int at = json.indexOf("\"" + n + "\"");
            assertTrue(at > last, n + " after the fields before it in " + json);
            last = at;
        }
        assertEquals(List.of("rewardProgress 2.5", "qInit 1.5", "explorationBonus 0.3", "doubleQ true"),
                ConfirmatoryAnalysis.learnerBeyondThesis(c));
        assertTrue(ConfirmatoryAnalysis.beyondThesis(c).containsAll(ConfirmatoryAnalysis.learnerBeyondThesis(c)));
        ExperimentConfig built = ExperimentConfig.builder().set(ConfigField.REWARD_PROGRESS, 2.5).set(ConfigField.Q_INIT, 1.5)
                .set(ConfigField.EXPLORATION_BONUS, 0.3).set(ConfigField.DOUBLE_Q, true).build();
        assertEquals(c, built);
    }

    @Test
    void outOfRangeValuesNameTheField() {
        assertEquals("p.json: field 'explorationBonus' must be in [0, 1000000] (0: no bonus), got -0.5",
                error("{\"explorationBonus\": -0.5}"));
        assertTrue(error("{\"qInit\": 2e6}").startsWith("p.json: field 'qInit' "), error("{\"qInit\": 2e6}"));
        assertTrue(error("{\"rewardProgress\": -1e7}").startsWith("p.json: field 'rewardProgress' "));
        assertTrue(error("{\"doubleQ\": 1}").contains("'doubleQ'"), error("{\"doubleQ\": 1}"));
        assertEquals("p.json: field 'qInit' is the STANDARD learner's and must keep its default under learner CST"
                + " (set 'learner' to STANDARD with it), got 1.0", error("{\"learner\": \"CST\", \"qInit\": 1.0}"));
        assertTrue(error("{\"learner\": \"CST\", \"doubleQ\": true}").contains("field 'doubleQ'"));
        ExperimentConfig cstProgress = ExperimentConfig.parse("{\"learner\": \"CST\", \"rewardProgress\": 1}", "p");
        assertEquals(1.0, cstProgress.rewards().progress(), "the progress reward is any learner's");
    }

    @Test
    void aSweepDesignSetsThemByName() {
        SweepDesign d = SweepDesign.parse("""
                {"name": "learner-factors", "profile": "spec", "configurations": ["EXP02-focus"], "seeds": [1],
                 "factors": [
                   {"name": "learner", "levels": {"thesis": {},
                     "all": {"rewardProgress": 4.0, "qInit": 2.0, "explorationBonus": 0.5, "doubleQ": true}}}],
                 "design": {"type": "full"}}
                """, "design.json");
        ExperimentConfig all = d.params(d.settings().get(1), d.tests().get(0));
        assertEquals(4.0, all.rewards().progress());
        assertEquals(new StandardOptions(2.0, 0.5, true), all.learner().standard());
        ExperimentConfig thesis = d.params(d.settings().get(0), d.tests().get(0));
        assertEquals(StandardOptions.DEFAULTS, thesis.learner().standard());
        // the thesis's and the attentive profiles run the CST learner: a level sets the standard one with them
        SweepDesign cst = SweepDesign.parse("""
                {"name": "on-attentive", "profile": "attentive", "configurations": ["EXP02-focus"], "seeds": [1],
                 "factors": [{"name": "q", "levels": {"double": {"learner": "STANDARD", "doubleQ": true}}}],
                 "design": {"type": "full"}}
                """, "design.json");
        assertTrue(cst.params(cst.settings().get(0), cst.tests().get(0)).learner().standard().doubleQ());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SweepDesign.parse("""
                {"name": "bad", "profile": "spec", "configurations": ["EXP02-focus"], "seeds": [1],
                 "factors": [{"name": "b", "levels": {"x": {"explorationBonus": -1}}}], "design": {"type": "full"}}
                """, "design.json"));
        assertTrue(e.getMessage().contains("field 'explorationBonus'"), e.getMessage());
    }
}
