package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.WinnerScope;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sensory.pioneer.ReadingConvention;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The fields of the group's code's settings, their checks, and the {@code thesis-code} profile. */
class ThesisCodeConfigTest {

    /** Each of the group's code's fields at a value other than its default. */
    static final Map<String, Object> NON_DEFAULT = Map.of("iorTauSMs", 1.0, "iorTauMMs", 20.0, "iorSigma", 500.0,
            "winnerScope", "BUFFER", "sonarNoDetection", "ZERO", "laserRounding", "CENTIMETRE", "laserOrder", "REVERSED");

    private static IllegalArgumentException bad(String json) {
        return assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.parse(json, "c.json"));
    }

    @Test
    void theFieldsReachTheAttentionParameters() {
        ExperimentConfig c = ExperimentConfig.parse("{\"iorTauSMs\": 1, \"iorTauMMs\": 20, \"iorSigma\": 500,"
                + " \"winnerScope\": \"BUFFER\", \"sonarNoDetection\": \"ZERO\", \"laserRounding\": \"CENTIMETRE\","
                + " \"laserOrder\": \"REVERSED\", \"directionScore\": \"CODE_RARITY\"}", "c.json");
        IorParameters ior = c.attention().ior();
        assertEquals(1.0, ior.tauSMs());
        assertEquals(20.0, ior.tauMMs());
        assertEquals(500.0, ior.sigma());
        assertEquals(IorParameters.DEFAULT_PRE_MS, ior.preMs());
        assertEquals(IorParameters.DEFAULT_INHIBITION_MS, ior.inhibitionMs());
        assertEquals(WinnerScope.BUFFER, c.attention().winnerScope());
        assertEquals(new ReadingConvention(ReadingConvention.SonarNoDetection.ZERO,
                ReadingConvention.LaserRounding.CENTIMETRE, ReadingConvention.LaserOrder.REVERSED),
                c.attention().features().readings());
        assertEquals(DirectionScore.CODE_RARITY, c.attention().features().directionScore());
        // written and read back
        assertEquals(c, ExperimentConfig.parse(c.toJson(), "again"));
        assertTrue(c.toJson().contains("\"iorSigma\" : 500.0"));
    }

    @Test
    void theDefaultsWriteNoNewFieldAndAFileWithoutThemKeepsTheSpecsValues() {
        String json = ExperimentConfig.defaults().toJson();
        for (String f : List.of("iorTauSMs", "iorTauMMs", "iorSigma", "winnerScope", "sonarNoDetection",
                "laserRounding", "laserOrder")) {
            assertFalse(json.contains(f), f);
        }
        ExperimentConfig c = ExperimentConfig.parse("{\"episodes\": 5}", "old.json");
        assertEquals(ExperimentConfig.defaults().attention(), c.attention());
        assertEquals(IorParameters.DEFAULTS, c.attention().ior());
        assertEquals(WinnerScope.CURRENT_MAP, c.attention().winnerScope());
        assertEquals(ReadingConvention.SPEC, c.attention().features().readings());
    }

    @Test
    void eachFieldIsRangeCheckedAndNamed() {
        assertEquals("c.json: field 'iorTauSMs' must be in (0, 1000000] ms, got 0",
                bad("{\"iorTauSMs\": 0}").getMessage());
        assertTrue(bad("{\"iorTauMMs\": 2e6}").getMessage().startsWith("c.json: field 'iorTauMMs'"));
        assertTrue(bad("{\"iorSigma\": -1}").getMessage().startsWith("c.json: field 'iorSigma'"));
        assertEquals("c.json: field 'iorTauSMs' must be below field 'iorTauMMs' (20.0), so that the kernel excites,"
                + " got 50.0", bad("{\"iorTauSMs\": 50, \"iorTauMMs\": 20}").getMessage());
        assertTrue(bad("{\"winnerScope\": \"ALL\"}").getMessage().contains("'winnerScope'"));
        assertTrue(bad("{\"sonarNoDetection\": 0}").getMessage().contains("'sonarNoDetection'"));
        assertTrue(bad("{\"laserRounding\": \"MM\"}").getMessage().contains("'laserRounding'"));
        assertTrue(bad("{\"laserOrder\": null}").getMessage().contains("'laserOrder'"));
    }

    @Test
    void theThesisCodeProfileSetsTheCodesValuesOverTheThesisProfile() {
        ExperimentConfig c = Profile.THESIS_CODE.config();
        assertEquals(DirectionScore.CODE_RARITY, c.attention().features().directionScore());
        assertEquals(new ReadingConvention(ReadingConvention.SonarNoDetection.ZERO,
                ReadingConvention.LaserRounding.CENTIMETRE, ReadingConvention.LaserOrder.AS_SCANNED),
                c.attention().features().readings());
        assertEquals(WinnerScope.BUFFER, c.attention().winnerScope());
        assertEquals(1.0, c.attention().ior().tauSMs());
        assertEquals(20.0, c.attention().ior().tauMMs());
        assertEquals(500.0, c.attention().ior().sigma());
        AgentSpec.Learner l = c.learner();
        assertEquals(LearnerSemantics.CST, l.semantics());
        assertEquals(0.1, l.gamma());
        assertEquals(0.5, l.alpha());
        // CST's e (the greedy action's probability) 0.1 throughout: ε = 1 − e = 0.9, never decayed, also in the tests
        assertEquals(CstOptions.EMeaning.GREEDY_IS_ONE_MINUS_EPSILON, l.cst().eMeaning());
        assertEquals(0.9, l.exploration().epsilonStart());
        assertEquals(0.9, l.exploration().epsilonEnd());
        assertEquals(0.9, l.exploration().testEpsilon());
        assertEquals(0.95, l.cst().stickiness());
        assertTrue(l.cst().prefill());
        assertFalse(c.protocol().testLearning());
        // over the thesis profile it changes exactly the code's settings
        List<String> d = c.differences(Profile.THESIS.config());
        assertEquals(Profile.thesisCode().size(), d.size(), d.toString());
        for (Map.Entry<String, Object> e : Profile.thesisCode().entrySet()) {
            assertTrue(d.stream().anyMatch(x -> x.startsWith(e.getKey() + ": ")), e.getKey());
        }
        assertEquals(Profile.THESIS_CODE, Profile.parse("thesis-code"));
        assertFalse(Profile.THESIS_CODE.deprecation().isPresent());
    }

    @Test
    void theBuilderSetsThemByField() {
        ExperimentConfig c = ExperimentConfig.builder().set(ConfigField.IOR_SIGMA, 500.0)
                .set(ConfigField.WINNER_SCOPE, WinnerScope.BUFFER).build();
        assertEquals(500.0, c.attention().ior().sigma());
        assertEquals(WinnerScope.BUFFER, c.attention().winnerScope());
        assertEquals(List.of("iorSigma: 500.0 vs 0.5", "winnerScope: \"BUFFER\" vs \"CURRENT_MAP\""),
                c.differences(ExperimentConfig.defaults()));
        assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.builder().set(ConfigField.IOR_SIGMA, 0.0)
                .build());
    }

    @Test
    void aNonAttentiveAgentKeepsOnlyTheSonarRule() {
        ExperimentConfig c = Profile.THESIS_CODE.config();
        Configuration exp01 = new Configuration(Experiment.EXP01, io.github.conaim.learning.StateMode.SONAR);
        ExperimentConfig used = c.effectiveFor(exp01);
        assertEquals(ReadingConvention.SPEC.withSonar(ReadingConvention.SonarNoDetection.ZERO),
                used.attention().features().readings());
        assertEquals(DirectionScore.AGREEMENT, used.attention().features().directionScore());
        assertEquals(WinnerScope.CURRENT_MAP, used.attention().winnerScope());
        assertEquals(List.of("sonarNoDetection: \"ZERO\" vs \"RANGE\""), Profile.THESIS.differences(
                Profile.THESIS.config().toBuilder().set(ConfigField.SONAR_NO_DETECTION,
                        ReadingConvention.SonarNoDetection.ZERO).build(), exp01));
        assertEquals(List.of(), Profile.THESIS.differences(Profile.THESIS.config().toBuilder()
                .set(ConfigField.WINNER_SCOPE, WinnerScope.BUFFER).build(), exp01));
    }

    @Test
    void ofKeepsTheNewAttentionSettings() {
        ExperimentConfig c = Profile.THESIS_CODE.config();
        ExperimentConfig again = ExperimentConfig.of(c.protocol(), c.learner(), c.rewards(), c.wheels(), c.rotation(),
                c.attention());
        assertEquals(c, again);
        assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.of(c.protocol(), c.learner(), c.rewards(),
                c.wheels(), c.rotation(), c.attention().withBufferSize(10)));
    }
}
