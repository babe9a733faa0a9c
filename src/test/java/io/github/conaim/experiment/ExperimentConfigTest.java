package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sensory.pioneer.DirectionScore;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ExperimentConfigTest {

    @TempDir
    Path dir;

    private static String error(String json) {
        return assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.parse(json, "p.json")).getMessage();
    }

    @Test
    void defaultsAreTheSpecValues() {
        ExperimentConfig c = ExperimentConfig.defaults();
        // SPEC §6: 1000 episodes of at most 700 actions; 3 test runs of at most 3000 actions
        assertEquals(1000, c.episodes());
        assertEquals(700, c.protocol().maxActions());
        assertEquals(3, c.testRuns());
        assertEquals(3000, c.protocol().testMaxActions());
        // SPEC §6: α = 0.5, γ = 0.9, ε 0.95 -> 0
        assertEquals(0.5, c.learner().alpha());
        assertEquals(0.9, c.learner().gamma());
        assertEquals(0.95, c.learner().exploration().epsilonStart());
        assertEquals(0.0, c.learner().exploration().epsilonEnd());
        // eq. 7.1: τ = 5, λ = 0.2
        assertEquals(5, c.learner().tau());
        assertEquals(0.2, c.learner().lambda());
        // eq. 7.3: forward 1, turns 0.5, nothing 0, collision 0
        assertEquals(1.0, c.rewards().forward());
        assertEquals(0.5, c.rewards().turn());
        assertEquals(0.0, c.rewards().doNothing());
        assertEquals(0.0, c.rewards().collision());
        // SPEC §1: 100 ms cycles; checkpoints every 50 episodes; windows of 50
        assertEquals(100, c.protocol().cyclePeriodMs());
        assertEquals(50, c.protocol().checkpointEvery());
        assertEquals(50, c.protocol().windowSize());
        // SPEC §4: eq. 6.2 as printed; SPEC §6: nearest laser hit >= 0.5 m
        assertEquals(DirectionScore.AGREEMENT, c.attention().features().directionScore());
        assertEquals(0.5, c.protocol().minStartClearance());
        // SPEC §6 action resolutions: forward (4, 4), turn left (0, 2), turn right (2, 0); the rotate
        // target is fixed when the rotation is chosen (docs/learning.md)
        assertEquals(new WheelCommand(4, 4), c.wheels().forward());
        assertEquals(new WheelCommand(0, 2), c.wheels().turnLeft());
        assertEquals(new WheelCommand(2, 0), c.wheels().turnRight());
        assertEquals(TargetLatch.ON_SELECTION, c.rotation().latch());
    }

    @Test
    void wheelSpeedsAndTheLatchAreParametersWithNamedErrors() {
        ExperimentConfig c = ExperimentConfig.parse("{\"turnLeftWheels\": [-2, 2], \"rotateLatch\": \"EVERY_CYCLE\"}",
                "p.json");
        assertEquals(new WheelCommand(-2, 2), c.wheels().turnLeft());
        assertEquals(TargetLatch.EVERY_CYCLE, c.rotation().latch());
        assertEquals("p.json: field 'turnRightWheels' must be two finite wheel speeds [left, right] in rad/s, got [1.0]",
                error("{\"turnRightWheels\": [1]}"));
        assertEquals("p.json: field 'rotateLatch' must be ON_SELECTION, ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE,"
                + " got \"SOMETIMES\"", error("{\"rotateLatch\": \"SOMETIMES\"}"));
    }

    @Test
    void missingFieldsKeepTheirDefaults() {
        ExperimentConfig c = ExperimentConfig.parse("{\"episodes\": 7, \"gamma\": 0.5, \"directionScore\": \"RARITY\"}",
                "p.json");
        assertEquals(7, c.episodes());
        assertEquals(0.5, c.learner().gamma());
        assertEquals(DirectionScore.RARITY, c.attention().features().directionScore());
        ExperimentConfig d = ExperimentConfig.builder().episodes(7).gamma(0.5).directionScore(DirectionScore.RARITY)
                .build();
        assertEquals(d, c);
        assertEquals(d.toJson(), c.toJson());
        assertEquals(ExperimentConfig.defaults().toJson(), ExperimentConfig.parse("{}", "p.json").toJson());
    }

    @Test
    void anUnknownFieldIsNamedWithTheKnownOnes() {
        String m = error("{\"episdes\": 7}");
        assertTrue(m.startsWith("p.json: unknown field 'episdes'; known fields: alpha, checkpointEvery, cstEMeaning,"
                + " cstPrefill, cstRewardAlignment, cstStickiness, cstTieOrder, cyclePeriodMs, directionScore, doubleQ,"
                + " episodes,"), m);
    }

    @Test
    void outOfRangeValuesNameTheSourceFieldAndValue() {
        assertEquals("p.json: field 'episodes' must not be negative, got -3", error("{\"episodes\": -3}"));
        assertEquals("p.json: field 'maxActions' must be positive, got 0", error("{\"maxActions\": 0}"));
        assertEquals("p.json: field 'testRuns' must not be negative, got -1", error("{\"testRuns\": -1}"));
        assertEquals("p.json: field 'alpha' must be in (0, 1], got 0.0", error("{\"alpha\": 0}"));
        assertEquals("p.json: field 'gamma' must be in [0, 1], got 1.5", error("{\"gamma\": 1.5}"));
        assertEquals("p.json: field 'epsilonStart' must be in [0, 1], got -0.1", error("{\"epsilonStart\": -0.1}"));
        assertEquals("p.json: field 'tau' must be at least 2, got 1", error("{\"tau\": 1}"));
        assertEquals("p.json: field 'lambda' must be a positive number, got 0.0", error("{\"lambda\": 0.0}"));
        assertEquals("p.json: field 'checkpointEvery' must be positive, got 0", error("{\"checkpointEvery\": 0}"));
        assertEquals("p.json: field 'directionScore' must be AGREEMENT, RARITY or CODE_RARITY, got \"AGREMENT\"",
                error("{\"directionScore\": \"AGREMENT\"}"));
        assertTrue(error("{\"minStartClearance\": 0.3}").startsWith("p.json: field 'minStartClearance' must be 0.5"));
    }

    @Test
    void valuesOfTheWrongTypeAreRefusedNotCoerced() {
        assertEquals("p.json: field 'gamma': expected a number, got \"high\"", error("{\"gamma\": \"high\"}"));
        // Jackson would read these as 0.9 and 2 episodes
        assertEquals("p.json: field 'gamma': expected a number, got \"0.9\"", error("{\"gamma\": \"0.9\"}"));
        assertEquals("p.json: field 'episodes': expected an integer, got 2.5", error("{\"episodes\": 2.5}"));
        assertEquals("p.json: field 'episodes' is null: give it a value or leave it out", error("{\"episodes\": null}"));
        assertEquals("p.json: field 'episodes': expected an integer, got true", error("{\"episodes\": true}"));
        // enums are names, not indices; booleans are JSON booleans
        assertEquals("p.json: field 'directionScore' must be AGREEMENT, RARITY or CODE_RARITY, got 3",
                error("{\"directionScore\": 3}"));
        assertEquals("p.json: field 'learner' must be STANDARD or CST, got 1", error("{\"learner\": 1}"));
        assertEquals("p.json: field 'learner' must be STANDARD or CST, got \"cst\"", error("{\"learner\": \"cst\"}"));
        assertEquals("p.json: field 'cstPrefill': expected true or false, got 1", error("{\"cstPrefill\": 1}"));
        assertEquals("p.json: field 'cstPrefill': expected true or false, got \"true\"",
                error("{\"cstPrefill\": \"true\"}"));
        assertEquals("p.json: field 'forwardWheels[1]': expected a number, got \"a\"",
                error("{\"forwardWheels\": [1, \"a\"]}"));
        assertEquals("p.json: field 'forwardWheels': expected an array of numbers, got 4",
                error("{\"forwardWheels\": 4}"));
        assertTrue(error("{\"episodes\": 10000000000}").startsWith("p.json: field 'episodes': expected an integer,"
                + " got 10000000000"));
    }

    @Test
    void textThatIsNotAnObjectOfParametersIsNamed() {
        assertEquals("p.json: empty configuration", error(""));
        assertEquals("p.json: empty configuration", error("null"));
        assertTrue(error("[1]").startsWith("p.json: expected a JSON object of parameters"));
        // NaN is not JSON
        assertTrue(error("{\"alpha\": NaN}").startsWith("p.json: not valid JSON at line 1"), error("{\"alpha\": NaN}"));
        assertEquals("p.json: not valid JSON at line 2, column 1: Unexpected end-of-input: expected close marker"
                + " for Object", error("{\"episodes\": 1\n"));
        assertTrue(error("{\"episodes\": 1, \"episodes\": 2}").contains("Duplicate field 'episodes'"));
    }

    @Test
    void everyFieldSurvivesARoundTrip() {
        ExperimentConfig c = ExperimentConfig.builder().episodes(11).maxActions(12).testRuns(0).testMaxActions(14)
                .alpha(0.25).gamma(0.125).epsilonStart(0.75).epsilonEnd(0.0625).tau(3).lambda(0.3).rewardForward(2.5)
                .rewardTurn(-0.5).rewardDoNothing(0.1).rewardCollision(-10).cyclePeriodMs(50).checkpointEvery(5)
                .windowSize(4).directionScore(DirectionScore.RARITY).build();
        ExperimentConfig back = ExperimentConfig.parse(c.toJson(), "round trip");
        assertEquals(c.toJson(), back.toJson());
        assertEquals(List.of(), back.differences(c));
        assertEquals(c, back);
        assertEquals(c.hashCode(), back.hashCode());
        assertEquals(0.1, back.rewards().doNothing());
        assertEquals(-10.0, back.rewards().collision());
        // every default differs from these values but minStartClearance, which has one valid value
        assertEquals(18, ExperimentConfig.defaults().differences(c).size());
    }

    @Test
    void differencesNameEachFieldWithBothValues() {
        ExperimentConfig a = ExperimentConfig.defaults();
        ExperimentConfig b = ExperimentConfig.builder().episodes(5).directionScore(DirectionScore.RARITY).build();
        assertEquals(List.of("episodes: 1000 vs 5", "directionScore: \"AGREEMENT\" vs \"RARITY\""), a.differences(b));
    }

    @Test
    void aBuilderMakesNewValuesAndLeavesTheOldOnesAlone() {
        ExperimentConfig a = ExperimentConfig.defaults();
        ExperimentConfig.Builder b = a.toBuilder().episodes(3).turnLeftWheels(-1, 1);
        ExperimentConfig three = b.build();
        ExperimentConfig four = b.episodes(4).turnLeftWheels(new WheelCommand(-3, 3)).build();
        assertEquals(1000, a.episodes());
        assertEquals(new WheelCommand(0, 2), a.wheels().turnLeft());
        assertEquals(3, three.episodes());
        assertEquals(new WheelCommand(-1, 1), three.wheels().turnLeft());
        assertEquals(4, four.episodes());
        assertEquals(new WheelCommand(-3, 3), four.wheels().turnLeft());
        assertEquals(List.of("episodes: 3 vs 4", "turnLeftWheels: [-1.0,1.0] vs [-3.0,3.0]"), three.differences(four));
        assertNotEquals(three, four);
        assertEquals(a, ExperimentConfig.builder().build());
    }

    @Test
    void aBuilderRefusesWhatAFileWouldNamingTheSource() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ExperimentConfig.builder().alpha(0).build("command line"));
        assertEquals("command line: field 'alpha' must be in (0, 1], got 0.0", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.builder().rotateLatch(null).build());
        assertEquals("parameters: field 'rotateLatch' must be ON_SELECTION, ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE,"
                + " got null", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.builder().forwardWheels(4, 13).build());
        assertEquals("parameters: field 'forwardWheels[1]' must be in [-12, 12] rad/s, got 13 (the wheels' limit)",
                e.getMessage());
    }

    @Test
    void theEnumsAreWrittenAndReadByTheirNames() {
        ExperimentConfig c = ExperimentConfig.builder().directionScore(DirectionScore.RARITY)
                .rotateLatch(TargetLatch.ON_SELECTION_OR_NEW_WINNER).learner(LearnerSemantics.CST)
                .salienceScaling(StateDiscretiser.SalienceScaling.ABSOLUTE).build();
        String json = c.toJson();
        assertTrue(json.contains("\"directionScore\" : \"RARITY\""), json);
        assertTrue(json.contains("\"rotateLatch\" : \"ON_SELECTION_OR_NEW_WINNER\""), json);
        assertTrue(json.contains("\"learner\" : \"CST\""), json);
        assertTrue(json.contains("\"salienceScaling\" : \"ABSOLUTE\""), json);
        assertEquals(c, ExperimentConfig.parse(json, "c.json"));
        // the typed spec gets the same constants
        AgentSpec spec = c.agentSpec(new Configuration(Experiment.EXP02, StateMode.SALIENCE));
        assertEquals(DirectionScore.RARITY, spec.attention().features().directionScore());
        assertEquals(TargetLatch.ON_SELECTION_OR_NEW_WINNER, spec.rotation().latch());
        // overrides may name an enum as JSON would, or give the constant
        ExperimentConfig agreement = c.toBuilder().directionScore(DirectionScore.AGREEMENT).build();
        assertEquals(agreement, c.with(Map.of("directionScore", "AGREEMENT"), "o"));
        assertEquals(agreement, c.with(Map.of("directionScore", DirectionScore.AGREEMENT), "o"));
    }

    @Test
    void theEpsilonsGoIntoTheSpecsExploration() {
        Configuration c = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
        assertEquals(AgentSpec.Exploration.THESIS, ExperimentConfig.defaults().agentSpec(c).learner().exploration());
        ExperimentConfig p = ExperimentConfig.builder().epsilonStart(0.7).epsilonEnd(0.15).testEpsilon(0.05).build();
        assertEquals(new AgentSpec.Exploration(0.7, 0.15, 0.05), p.agentSpec(c).learner().exploration());
    }

    @Test
    void theLaterFieldsAreWrittenOnlyWhenTheyAreNotTheirDefaults() {
        String defaults = ExperimentConfig.defaults().toJson();
        for (String later : List.of("rotateMaxAngularSpeed", "learner", "cstPrefill", "testEpsilon", "testLearning")) {
            assertFalse(defaults.contains("\"" + later + "\""), later);
        }
        assertTrue(defaults.endsWith("\"rotateLatch\" : \"ON_SELECTION\"\n}"), defaults);
        String set = ExperimentConfig.builder().testLearning(true).build().toJson();
        // the same text up to the last first-format field, then the one later field
        assertEquals(defaults.substring(0, defaults.lastIndexOf('\n')) + ",\n  \"testLearning\" : true\n}", set);
    }

    @Test
    void loadNamesTheFile() throws IOException {
        Path f = dir.resolve("params.json");
        Files.writeString(f, "{\"testRuns\": 2}");
        assertEquals(2, ExperimentConfig.load(f).testRuns());
        Files.writeString(f, "{\"alpha\": 2}");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.load(f));
        assertEquals(f + ": field 'alpha' must be in (0, 1], got 2.0", e.getMessage());
        Path missing = dir.resolve("nope.json");
        e = assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.load(missing));
        assertEquals(missing + ": no such file", e.getMessage());
    }

    @Test
    void finiteButAbsurdValuesAndNullsAreRefusedByTheirRange() {
        assertEquals("p.json: field 'rewardForward' must be in [-1000000, 1000000], got 1.0E308",
                error("{\"rewardForward\": 1e308}"));
        assertEquals("p.json: field 'forwardWheels[1]' must be in [-12, 12] rad/s, got -12.5 (the wheels' limit)",
                error("{\"forwardWheels\": [4, -12.5]}"));
        assertEquals("p.json: field 'cyclePeriodMs' must be in [1, 10000] ms, got 2000000000",
                error("{\"cyclePeriodMs\": 2000000000}"));
        assertEquals("p.json: field 'tau' must be in [2, 20], got 21", error("{\"tau\": 21}"));
        assertEquals("p.json: field 'episodes' must be in [0, 10000000], got 10000001", error("{\"episodes\": 10000001}"));
        // null is never a value in a file: one message for every field
        assertEquals("p.json: field 'directionScore' is null: give it a value or leave it out",
                error("{\"directionScore\": null}"));
        assertEquals("p.json: field 'rotateLatch' is null: give it a value or leave it out",
                error("{\"rotateLatch\": null}"));
    }

    @Test
    void theQTableMustFitInMemory() {
        Configuration exp02 = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
        assertEquals(390_625L * 3 * 8, QTableBudget.bytes(ExperimentConfig.defaults(), exp02)); // 5^8 states × 3 actions × 8 B
        ExperimentConfig c = ExperimentConfig.builder().tau(20).build();
        String m = assertThrows(IllegalArgumentException.class, () -> QTableBudget.require(c, List.of(exp02), 2)).getMessage();
        assertTrue(m.startsWith("field 'tau' = 20: EXP02-salience's Q table of 25600000000 states × 3 actions × 2 runs"
                + " in parallel (--jobs): needs about 1.1 TiB"), m);
    }

    /** The config.json of a stored run of the spec profile, as the first results format wrote it. */
    private static final String STORED = """
            {
              "episodes" : 1000,
              "maxActions" : 700,
              "testRuns" : 3,
              "testMaxActions" : 3000,
              "alpha" : 0.5,
              "gamma" : 0.9,
              "epsilonStart" : 0.95,
              "epsilonEnd" : 0.0,
              "tau" : 5,
              "lambda" : 0.2,
              "rewardForward" : 1.0,
              "rewardTurn" : 0.5,
              "rewardDoNothing" : 0.0,
              "rewardCollision" : 0.0,
              "cyclePeriodMs" : 100,
              "checkpointEvery" : 50,
              "windowSize" : 50,
              "directionScore" : "AGREEMENT",
              "minStartClearance" : 0.5,
              "forwardWheels" : [ 4.0, 4.0 ],
              "turnLeftWheels" : [ 0.0, 2.0 ],
              "turnRightWheels" : [ 2.0, 0.0 ],
              "rotateLatch" : "ON_SELECTION"
            }
            """;

    /** A config.json with every kind of field off its default, the later ones included, as the library wrote it. */
    private static final String STORED_LATER = """
            {
              "episodes" : 300,
              "maxActions" : 700,
              "testRuns" : 3,
              "testMaxActions" : 3000,
              "alpha" : 0.25,
              "gamma" : 0.9,
              "epsilonStart" : 0.95,
              "epsilonEnd" : 0.0,
              "tau" : 5,
              "lambda" : 0.2,
              "rewardForward" : 1.0,
              "rewardTurn" : 0.5,
              "rewardDoNothing" : 0.0,
              "rewardCollision" : -1.0,
              "cyclePeriodMs" : 50,
              "checkpointEvery" : 50,
              "windowSize" : 50,
              "directionScore" : "RARITY",
              "minStartClearance" : 0.5,
              "forwardWheels" : [ 4.0, 4.0 ],
              "turnLeftWheels" : [ -2.0, 2.0 ],
              "turnRightWheels" : [ 2.0, 0.0 ],
              "rotateLatch" : "EVERY_CYCLE",
              "rotateMaxAngularSpeed" : 3.0,
              "learner" : "CST",
              "cstEMeaning" : "GREEDY_IS_EPSILON",
              "cstRewardAlignment" : "SHIFTED",
              "cstPrefill" : true,
              "cstTieOrder" : "ACTION_ORDER",
              "cstStickiness" : 0.5,
              "salienceScaling" : "ABSOLUTE",
              "testEpsilon" : 0.1,
              "testLearning" : true,
              "rewardNovelty" : 0.3,
              "topDownWeight" : 2.0
            }
            """;

    @Test
    void aStoredConfigReadsBackToTheSameRunAndTheSameText() {
        ExperimentConfig spec = ExperimentConfig.parse(STORED, "config.json");
        assertEquals(STORED, spec.toJson() + "\n");
        assertEquals(ExperimentConfig.defaults(), spec);
        assertEquals(Profile.SPEC.config(), spec);
        ExperimentConfig later = ExperimentConfig.parse(STORED_LATER, "config.json");
        assertEquals(STORED_LATER, later.toJson() + "\n");
        assertEquals(LearnerSemantics.CST, later.learner().semantics());
        assertEquals(new CstOptions(CstOptions.EMeaning.GREEDY_IS_EPSILON, CstOptions.RewardAlignment.SHIFTED, true,
                CstOptions.TieOrder.ACTION_ORDER, 0.5), later.learner().cst());
        assertEquals(new AgentSpec.Exploration(0.95, 0.0, 0.1), later.learner().exploration());
        assertEquals(new AgentSpec.Rewards(1.0, 0.5, 0.0, -1.0, 0.3), later.rewards());
        assertEquals(new AgentSpec.Rotation(3.0, TargetLatch.EVERY_CYCLE), later.rotation());
        assertEquals(new WheelCommand(-2, 2), later.wheels().turnLeft());
        assertEquals(new Protocol(300, 700, 3, 3000, true, 50, 50, 0.5, 50), later.protocol());
        assertEquals(2.0, later.attention().topDown().weight());
        assertEquals(DirectionScore.RARITY, later.attention().features().directionScore());
        assertEquals(later, ExperimentConfig.parse(later.toString(), "one line"));
    }

    @Test
    void everyProfileAndEverySweepSettingRoundTrips() {
        List<ExperimentConfig> all = new java.util.ArrayList<>();
        for (Profile p : Profile.values()) {
            all.add(p.config());
        }
        for (String design : List.of("study", "study-2", "study-3", "study-topdown")) {
            io.github.conaim.experiment.study.SweepDesign d = io.github.conaim.experiment.study.SweepDesign.load(
                    Path.of("docs", design, "design.json"));
            for (var t : d.settings()) {
                for (var test : d.tests()) {
                    all.add(d.params(t, test));
                }
            }
        }
        assertTrue(all.size() > 100, "configurations: " + all.size());
        for (ExperimentConfig c : all) {
            ExperimentConfig back = ExperimentConfig.parse(c.toJson(), "round trip");
            assertEquals(c.toJson(), back.toJson());
            assertEquals(c, back);
            assertEquals(c.hashCode(), back.hashCode());
            assertEquals(c, c.toBuilder().build());
            assertEquals(List.of(), c.differences(back));
        }
    }

    @Test
    void theFieldListIsTheJsonsAndEachFieldReadsItsRecord() {
        ExperimentConfig later = ExperimentConfig.parse(STORED_LATER, "config.json");
        List<String> names = ConfigField.ALL.stream().map(ConfigField::name).toList();
        List<String> written = new java.util.ArrayList<>();
        later.with(ThesisCodeConfigTest.NON_DEFAULT, "o").with(Map.of("cstTieOrder", "NAME_HASH"), "o").toJson().lines().filter(l -> l.startsWith("  \""))
                .forEach(l -> written.add(l.substring(3, l.indexOf('"', 3))));
        written.add(names.indexOf("cstTieOrder"), "cstTieOrder");
        // the learner's factors beyond the thesis keep their defaults under the CST learner: not written
        List<String> standardOnly = List.of("rewardProgress", "qInit", "explorationBonus", "doubleQ");
        assertEquals(names.stream().filter(n -> !standardOnly.contains(n)).toList(), written);
        assertEquals(names.subList(names.size() - 4, names.size()), standardOnly);
        assertEquals(39 + ThesisCodeConfigTest.NON_DEFAULT.size(), names.size());
        assertEquals(List.of("testRuns", "testMaxActions", "testEpsilon", "testLearning"), ExperimentConfig.TEST_FIELDS);
        assertEquals(300, ConfigField.EPISODES.get(later));
        assertEquals(0.25, ConfigField.ALPHA.get(later));
        assertEquals(LearnerSemantics.CST, ConfigField.LEARNER.get(later));
        assertEquals(2.0, ConfigField.TOP_DOWN_WEIGHT.get(later));
        assertEquals(0.0, ConfigField.TOP_DOWN_WEIGHT.defaultValue());
        assertEquals(1000, ConfigField.EPISODES.defaultValue());
        for (ConfigField<?> f : ConfigField.ALL) {
            assertEquals(f.name(), f.toString());
            assertTrue(!f.meaning().isBlank() && !f.validRange().isBlank(), f.name());
            assertEquals(f.later(), names.indexOf(f.name()) > names.indexOf("rotateLatch"), f.name());
        }
    }

    @Test
    void theProtocolChecksItsFieldsByTheirJsonNames() {
        assertEquals(Protocol.THESIS, ExperimentConfig.defaults().protocol());
        assertEquals(new Protocol(1000, 700, 3, 3000, false, 50, 50, 0.5, 100), Protocol.THESIS);
        assertEquals("field 'episodes' must not be negative, got -1", assertThrows(IllegalArgumentException.class,
                () -> new Protocol(-1, 700, 3, 3000, false, 50, 50, 0.5, 100)).getMessage());
        assertEquals("field 'cyclePeriodMs' must be in [1, 10000] ms, got 10001", assertThrows(
                IllegalArgumentException.class, () -> new Protocol(1, 1, 0, 1, false, 1, 1, 0.5, 10001)).getMessage());
        assertEquals("field 'windowSize' must be positive, got 0", assertThrows(IllegalArgumentException.class,
                () -> new Protocol(1, 1, 0, 1, false, 1, 0, 0.5, 100)).getMessage());
        assertTrue(assertThrows(IllegalArgumentException.class, () -> new Protocol(1, 1, 0, 1, false, 1, 1, 0.4, 100))
                .getMessage().startsWith("field 'minStartClearance' must be 0.5"));
        assertEquals(new Protocol(5, 700, 2, 3000, false, 50, 50, 0.5, 100),
                ExperimentConfig.builder().episodes(5).testRuns(2).build().protocol());
        // the builder names its source in front of the protocol's message
        assertEquals("p.json: field 'testMaxActions' must be positive, got 0", error("{\"testMaxActions\": 0}"));
    }


    @Test
    void theTypedPartsMakeTheSameParametersAsTheFlatFieldsAndAreCheckedAlike() {
        ExperimentConfig flat = ExperimentConfig.defaults().toBuilder().episodes(300).rewardCollision(-1).tau(4)
                .testEpsilon(0.05).topDownWeight(2).build();
        ExperimentConfig typed = ExperimentConfig.of(flat.protocol(), flat.learner(), flat.rewards(), flat.wheels(),
                flat.rotation(), flat.attention());
        assertEquals(flat, typed);
        assertEquals(flat.toJson(), typed.toJson());
        AgentSpec.Learner wide = new AgentSpec.Learner(flat.learner().semantics(), flat.learner().cst(), 0.5, 0.9, 21,
                0.2, flat.learner().salienceScaling());
        String m = assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.of(flat.protocol(), wide,
                flat.rewards(), flat.wheels(), flat.rotation(), flat.attention())).getMessage();
        assertTrue(m.contains("'tau'") && m.contains("21"), m);
        String a = assertThrows(IllegalArgumentException.class, () -> ExperimentConfig.of(flat.protocol(),
                flat.learner(), flat.rewards(), flat.wheels(), flat.rotation(), flat.attention().withBufferSize(3)))
                .getMessage();
        assertTrue(a.contains("only the attention pathway's direction score and top-down map"), a);
    }
}
