package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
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
        assertEquals(1000, c.episodes);
        assertEquals(700, c.maxActions);
        assertEquals(3, c.testRuns);
        assertEquals(3000, c.testMaxActions);
        // SPEC §6: α = 0.5, γ = 0.9, ε 0.95 -> 0
        assertEquals(0.5, c.alpha);
        assertEquals(0.9, c.gamma);
        assertEquals(0.95, c.epsilonStart);
        assertEquals(0.0, c.epsilonEnd);
        // eq. 7.1: τ = 5, λ = 0.2
        assertEquals(5, c.tau);
        assertEquals(0.2, c.lambda);
        // eq. 7.3: forward 1, turns 0.5, nothing 0, collision 0
        assertEquals(1.0, c.rewardForward);
        assertEquals(0.5, c.rewardTurn);
        assertEquals(0.0, c.rewardDoNothing);
        assertEquals(0.0, c.rewardCollision);
        // SPEC §1: 100 ms cycles; checkpoints every 50 episodes; windows of 50
        assertEquals(100, c.cyclePeriodMs);
        assertEquals(50, c.checkpointEvery);
        assertEquals(50, c.windowSize);
        // SPEC §4: eq. 6.2 as printed; SPEC §6: nearest laser hit >= 0.5 m
        assertEquals("AGREEMENT", c.directionScore);
        assertEquals(0.5, c.minStartClearance);
        // SPEC §6 action resolutions: forward (4, 4), turn left (0, 2), turn right (2, 0); the rotate
        // target is fixed when the rotation is chosen (docs/learning.md)
        assertArrayEquals(new double[] {4, 4}, c.forwardWheels);
        assertArrayEquals(new double[] {0, 2}, c.turnLeftWheels);
        assertArrayEquals(new double[] {2, 0}, c.turnRightWheels);
        assertEquals("ON_SELECTION", c.rotateLatch);
    }

    @Test
    void wheelSpeedsAndTheLatchAreParametersWithNamedErrors() {
        ExperimentConfig c = ExperimentConfig.parse("{\"turnLeftWheels\": [-2, 2], \"rotateLatch\": \"EVERY_CYCLE\"}",
                "p.json");
        assertArrayEquals(new double[] {-2, 2}, c.turnLeftWheels);
        assertEquals("EVERY_CYCLE", c.rotateLatch);
        assertEquals("p.json: field 'turnRightWheels' must be two finite wheel speeds [left, right] in rad/s, got [1.0]",
                error("{\"turnRightWheels\": [1]}"));
        assertEquals("p.json: field 'rotateLatch' must be ON_SELECTION, ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE,"
                + " got \"SOMETIMES\"", error("{\"rotateLatch\": \"SOMETIMES\"}"));
    }

    @Test
    void missingFieldsKeepTheirDefaults() {
        ExperimentConfig c = ExperimentConfig.parse("{\"episodes\": 7, \"gamma\": 0.5, \"directionScore\": \"RARITY\"}",
                "p.json");
        assertEquals(7, c.episodes);
        assertEquals(0.5, c.gamma);
        assertEquals("RARITY", c.directionScore);
        ExperimentConfig d = ExperimentConfig.defaults();
        d.episodes = 7;
        d.gamma = 0.5;
        d.directionScore = "RARITY";
        assertEquals(d.toJson(), c.toJson());
        assertEquals(ExperimentConfig.defaults().toJson(), ExperimentConfig.parse("{}", "p.json").toJson());
    }

    @Test
    void anUnknownFieldIsNamedWithTheKnownOnes() {
        String m = error("{\"episdes\": 7}");
        assertTrue(m.startsWith("p.json: unknown field 'episdes'; known fields: alpha, checkpointEvery, cstEMeaning,"
                + " cstPrefill, cstRewardAlignment, cstStickiness, cstTieOrder, cyclePeriodMs, directionScore, episodes,"), m);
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
        assertEquals("p.json: field 'directionScore' must be AGREEMENT or RARITY, got \"AGREMENT\"",
                error("{\"directionScore\": \"AGREMENT\"}"));
        assertTrue(error("{\"minStartClearance\": 0.3}").startsWith("p.json: field 'minStartClearance' must be 0.5"));
    }

    @Test
    void valuesOfTheWrongTypeAreRefusedNotCoerced() {
        assertEquals("p.json: field 'gamma': expected a number, got \"high\"", error("{\"gamma\": \"high\"}"));
        // Jackson would read these as 0.9 and 2 episodes
        assertEquals("p.json: field 'gamma': expected a number, got \"0.9\"", error("{\"gamma\": \"0.9\"}"));
        assertEquals("p.json: field 'episodes': expected an integer, got 2.5", error("{\"episodes\": 2.5}"));
        assertEquals("p.json: field 'episodes': expected an integer, got null", error("{\"episodes\": null}"));
        assertEquals("p.json: field 'episodes': expected an integer, got true", error("{\"episodes\": true}"));
        assertEquals("p.json: field 'directionScore': expected a string, got 3", error("{\"directionScore\": 3}"));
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
        ExperimentConfig c = new ExperimentConfig();
        c.episodes = 11;
        c.maxActions = 12;
        c.testRuns = 0;
        c.testMaxActions = 14;
        c.alpha = 0.25;
        c.gamma = 0.125;
        c.epsilonStart = 0.75;
        c.epsilonEnd = 0.0625;
        c.tau = 3;
        c.lambda = 0.3;
        c.rewardForward = 2.5;
        c.rewardTurn = -0.5;
        c.rewardDoNothing = 0.1;
        c.rewardCollision = -10;
        c.cyclePeriodMs = 50;
        c.checkpointEvery = 5;
        c.windowSize = 4;
        c.directionScore = "RARITY";
        ExperimentConfig back = ExperimentConfig.parse(c.toJson(), "round trip");
        assertEquals(c.toJson(), back.toJson());
        assertEquals(List.of(), back.differences(c));
        assertEquals(0.1, back.rewardDoNothing);
        assertEquals(-10.0, back.rewardCollision);
        // every default differs from these values but minStartClearance, which has one valid value
        assertEquals(18, ExperimentConfig.defaults().differences(c).size());
    }

    @Test
    void differencesNameEachFieldWithBothValues() {
        ExperimentConfig a = ExperimentConfig.defaults();
        ExperimentConfig b = ExperimentConfig.defaults();
        b.episodes = 5;
        b.directionScore = "RARITY";
        assertEquals(List.of("episodes: 1000 vs 5", "directionScore: \"AGREEMENT\" vs \"RARITY\""), a.differences(b));
    }

    @Test
    void aCopyIsIndependent() {
        ExperimentConfig a = ExperimentConfig.defaults();
        ExperimentConfig b = a.copy();
        assertNotSame(a, b);
        b.episodes = 3;
        assertEquals(1000, a.episodes);
    }

    @Test
    void loadNamesTheFile() throws IOException {
        Path f = dir.resolve("params.json");
        Files.writeString(f, "{\"testRuns\": 2}");
        assertEquals(2, ExperimentConfig.load(f).testRuns);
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
        assertEquals("p.json: field 'directionScore' must be AGREEMENT or RARITY, got null",
                error("{\"directionScore\": null}"));
        assertEquals("p.json: field 'rotateLatch' must be ON_SELECTION, ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE,"
                + " got null", error("{\"rotateLatch\": null}"));
    }

    @Test
    void theQTableMustFitInMemory() {
        ExperimentConfig c = ExperimentConfig.defaults();
        Configuration exp02 = new Configuration(ExperimentId.EXP02, io.github.conaim.learning.StateMode.SALIENCE);
        assertEquals(390_625L * 3 * 8, c.tableBytes(exp02)); // 5^8 states × 3 actions × 8 bytes
        c.tau = 20;
        String m = assertThrows(IllegalArgumentException.class, () -> c.requireMemory(List.of(exp02), 2)).getMessage();
        assertTrue(m.startsWith("field 'tau' = 20: EXP02-salience's Q table of 25600000000 states × 3 actions × 2 runs"
                + " in parallel (--jobs): needs about 1.1 TiB"), m);
    }
}
