package io.github.conaim.experiment.results;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ResultsStoreTest {

    static final Configuration SALIENCE = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
    static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
    /** Test runs of EXP02: forward, rotate towards the winner, do nothing. */
    static final int[][] COUNTS = {{100, 50, 5}, {120, 40, 3}, {90, 60, 9}};

    @TempDir
    Path out;

    private static Set<String> files(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).collect(Collectors.toSet());
        }
    }

    @Test
    void writeThenReadGivesTheSameRun() {
        RunResult attentive = SyntheticRuns.run(SALIENCE, 3, 25, COUNTS);
        RunResult plain = SyntheticRuns.run(EXP01, 0, 12, new int[][] {{1, 2, 3, 4}});
        Path a = ResultsStore.write(out, attentive);
        Path b = ResultsStore.write(out, plain);
        assertEquals(out.resolve("EXP02-salience").resolve("seed-3"), a);
        assertEquals(out.resolve("EXP01-sonar").resolve("seed-0"), b);
        RunResult readA = ResultsStore.read(a);
        RunResult readB = ResultsStore.read(b);
        assertEquals(attentive, readA);
        assertEquals(plain, readB);
        assertEquals(attentive.hashCode(), readA.hashCode());
        assertEquals(40, readA.attention().size());
        assertTrue(readB.attention().isEmpty());

        RunResult resumed = new RunResult(plain.configuration(), 5, plain.config(), plain.actionNames(), plain.train(),
                plain.test(), plain.testTrajectories(), plain.attention(), 1.5, 99, 8);
        assertEquals(resumed, ResultsStore.read(ResultsStore.write(out, resumed)));
    }

    @Test
    void theFolderHoldsTheFilesOfTheLayoutAndNoTemporaryFiles() throws IOException {
        Path dir = ResultsStore.write(out, SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
        assertEquals(Set.of("config.json", "train.csv", "test.csv", "test-trajectory-0.csv", "test-trajectory-1.csv",
                "test-trajectory-2.csv", "test-attention-0.csv", "summary.json"), files(dir));
        assertEquals("t_ms,x,y,yaw", Files.readAllLines(dir.resolve("test-trajectory-1.csv")).get(0));
        assertEquals("t_ms,salience0,salience1,salience2,salience3,salience4,salience5,salience6,salience7,winner",
                Files.readAllLines(dir.resolve("test-attention-0.csv")).get(0));
        Path plain = ResultsStore.write(out, SyntheticRuns.run(EXP01, 1, 5, new int[][] {{1, 2, 3, 4}}));
        assertFalse(files(plain).contains("test-attention-0.csv"));
        // summary.json is written after every other file
        FileTime summary = Files.getLastModifiedTime(dir.resolve("summary.json"));
        for (String f : files(dir)) {
            assertTrue(Files.getLastModifiedTime(dir.resolve(f)).compareTo(summary) <= 0, f);
        }
    }

    @Test
    void summaryHoldsTheMeansComputedByHand() throws IOException {
        RunResult run = SyntheticRuns.run(SALIENCE, 2, 10, COUNTS);
        JsonNode s = new ObjectMapper().readTree(ResultsStore.write(out, run).resolve("summary.json").toFile());
        assertEquals(1, s.get("formatVersion").asInt());
        assertEquals("EXP02-salience", s.get("slug").asText());
        assertEquals("EXP02", s.get("experiment").asText());
        assertEquals("SALIENCE", s.get("mode").asText());
        assertEquals(2, s.get("seed").asLong());
        assertEquals(10, s.get("episodes").asInt());
        assertEquals(3, s.get("testRuns").asInt());
        // SyntheticRuns: wall 12.5 + seed s, cycles 1000 · episodes + 7
        assertEquals(14.5, s.get("wallSeconds").asDouble());
        assertEquals(10_007, s.get("totalCycles").asLong());
        assertEquals(10_007 / 14.5, s.get("cyclesPerSecond").asDouble(), 1e-9);
        JsonNode counts = s.get("testActionCountsMean");
        assertEquals((100 + 120 + 90) / 3.0, counts.get("MOVE_FORWARD").asDouble(), 1e-12);
        assertEquals(50.0, counts.get("ROTATE_TOWARDS_WINNER").asDouble(), 1e-12);
        assertEquals(17 / 3.0, counts.get("DO_NOTHING").asDouble(), 1e-12);
        // test run k: steps = sum of its counts, reward 0.7 · steps, run 1 collided
        JsonNode test = s.get("test");
        assertEquals((155 + 163 + 159) / 3.0, test.get("meanSteps").asDouble(), 1e-12);
        assertEquals(0.7 * (155 + 163 + 159) / 3.0, test.get("meanReward").asDouble(), 1e-9);
        assertEquals(1, test.get("collisions").asInt());
        assertEquals(1 / 3.0, test.get("collisionRate").asDouble(), 1e-12);
        assertEquals(10, s.get("train").get("episodes").asInt());
        JsonNode thesis = s.get("thesis");
        assertEquals("SALIENCE", thesis.get("column").asText());
        assertEquals("ROTATE_TOWARDS_WINNER", thesis.get("measure").asText());
        assertEquals(1692.66, thesis.get("thesisValue").asDouble());
        assertEquals(50.0, thesis.get("measured").asDouble(), 1e-12);

        JsonNode plain = new ObjectMapper().readTree(ResultsStore.write(out,
                SyntheticRuns.run(EXP01, 1, 4, new int[][] {{10, 3, 4, 1}, {10, 5, 6, 1}})).resolve("summary.json")
                .toFile());
        assertEquals("NON_ATTENTIVE", plain.get("thesis").get("column").asText());
        assertEquals("TURN_LEFT+TURN_RIGHT", plain.get("thesis").get("measure").asText());
        assertEquals(((3 + 4) + (5 + 6)) / 2.0, plain.get("thesis").get("measured").asDouble(), 1e-12);
        assertEquals(261.66, plain.get("thesis").get("thesisValue").asDouble());
    }

    @Test
    void anInterruptedRewriteLeavesAnIncompleteRunAndNoTemporaryFiles() throws IOException {
        Path dir = ResultsStore.write(out, SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
        assertTrue(ResultsStore.isComplete(dir));
        // the attention trace is the last file before the summary: make its write fail
        Files.delete(dir.resolve("test-attention-0.csv"));
        Files.createDirectories(dir.resolve("test-attention-0.csv").resolve("blocker"));
        assertThrows(UncheckedIOException.class, () -> ResultsStore.write(out, SyntheticRuns.run(SALIENCE, 1, 6,
                COUNTS)));
        assertFalse(ResultsStore.isComplete(dir), "the summary of the old run must be gone");
        assertTrue(files(dir).stream().noneMatch(f -> f.endsWith(".tmp")), files(dir).toString());
        ResultsScan scan = ResultsStore.scan(List.of(out));
        assertTrue(scan.runs().isEmpty());
        assertEquals(1, scan.incomplete().size());
        assertTrue(scan.incomplete().get(0).reason().contains("no summary.json"), scan.incomplete().get(0).reason());
    }

    @Test
    void rewritingWithFewerTestRunsRemovesTheirTrajectories() throws IOException {
        ResultsStore.write(out, SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
        Path dir = ResultsStore.write(out, SyntheticRuns.run(SALIENCE, 1, 5, new int[][] {{1, 2, 3}}));
        assertTrue(Files.exists(dir.resolve("test-trajectory-0.csv")));
        assertFalse(Files.exists(dir.resolve("test-trajectory-1.csv")));
        assertFalse(Files.exists(dir.resolve("test-trajectory-2.csv")));
        assertEquals(1, ResultsStore.read(dir).test().size());
    }

    private Path stored() {
        return ResultsStore.write(out, SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
    }

    private static String error(Path dir) {
        return assertThrows(ResultsFormatException.class, () -> ResultsStore.read(dir)).getMessage();
    }

    @Test
    void aCorruptSummaryIsAnErrorNamingTheFile() throws IOException {
        Path dir = stored();
        String text = Files.readString(dir.resolve("summary.json"));
        Files.writeString(dir.resolve("summary.json"), text.substring(0, text.length() / 2));
        String m = error(dir);
        assertTrue(m.startsWith(dir.resolve("summary.json") + ": not valid JSON"), m);
    }

    @Test
    void summaryFieldsAreChecked() throws IOException {
        Path dir = stored();
        Path file = dir.resolve("summary.json");
        ObjectMapper json = new ObjectMapper();
        ObjectNode good = (ObjectNode) json.readTree(file.toFile());

        ObjectNode s = good.deepCopy();
        s.remove("seed");
        Files.writeString(file, s.toString());
        assertTrue(error(dir).contains("field 'seed' must be an integer"), error(dir));

        s = good.deepCopy();
        s.put("formatVersion", 2);
        Files.writeString(file, s.toString());
        assertTrue(error(dir).contains("field 'formatVersion': this reader knows version 1, got 2"), error(dir));

        s = good.deepCopy();
        s.put("mode", "VISION");
        Files.writeString(file, s.toString());
        assertTrue(error(dir).contains("field 'mode': unknown mode \"VISION\""), error(dir));

        s = good.deepCopy();
        s.put("episodes", 6);
        Files.writeString(file, s.toString());
        String m = error(dir);
        assertTrue(m.startsWith(dir.resolve("config.json") + ": field 'episodes' is 5, but summary.json field"
                + " 'episodes' says 6: the files are of different runs"), m);
        Path config = dir.resolve("config.json");
        String stored = Files.readString(config);
        Files.writeString(config, stored.replace("\"episodes\" : 5,", "\"episodes\" : 6,"));
        m = error(dir);
        assertTrue(m.startsWith(dir.resolve("train.csv") + ": 5 episodes, but summary.json field 'episodes' says 6"),
                m);
        Files.writeString(config, stored);

        s = good.deepCopy();
        s.put("seed", 4);
        Files.writeString(file, s.toString());
        assertTrue(error(dir).contains("describes EXP02-salience/seed-4, but the folder is EXP02-salience/seed-1"),
                error(dir));
    }

    @Test
    void aMissingColumnIsAnErrorNamingTheFile() throws IOException {
        Path dir = stored();
        Path train = dir.resolve("train.csv");
        List<String> lines = Files.readAllLines(train);
        StringBuilder cut = new StringBuilder();
        for (String l : lines) {
            cut.append(l, 0, l.lastIndexOf(',')).append('\n'); // drop the DO_NOTHING column
        }
        Files.writeString(train, cut.toString());
        String m = error(dir);
        assertTrue(m.startsWith(train + ": line 1: action columns [MOVE_FORWARD, ROTATE_TOWARDS_WINNER], expected "
                + "[MOVE_FORWARD, ROTATE_TOWARDS_WINNER, DO_NOTHING]"), m);

        Path traj = stored().resolve("test-trajectory-2.csv");
        List<String> t = Files.readAllLines(traj);
        t.set(3, t.get(3).replaceFirst(",[^,]*$", ""));
        Files.write(traj, t);
        m = error(dir);
        assertEquals(traj + ": line 4: 3 columns, the header has 4", m);

        Path att = stored().resolve("test-attention-0.csv");
        List<String> a = Files.readAllLines(att);
        a.set(2, a.get(2).replaceFirst(",[^,]*$", ",9"));
        Files.write(att, a);
        m = error(dir);
        assertTrue(m.startsWith(att + ": line 3, column 'winner': 9 is neither -1"), m);

        stored();
        Files.delete(dir.resolve("test-trajectory-1.csv"));
        assertEquals(dir.resolve("test-trajectory-1.csv") + ": no such file", error(dir));

        stored();
        Files.writeString(dir.resolve("config.json"), "{\"episodes\": -3}");
        m = error(dir);
        assertTrue(m.startsWith(dir.resolve("config.json") + ": field 'episodes' must not be negative"), m);
    }

    @Test
    void scanMergesFoldersAndListsIncompleteRuns() throws IOException {
        Path batchA = out.resolve("job-a");
        Path batchB = out.resolve("nested").resolve("job-b");
        ResultsStore.write(batchA, SyntheticRuns.run(SALIENCE, 2, 5, COUNTS));
        ResultsStore.write(batchB, SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
        ResultsStore.write(batchB, SyntheticRuns.run(EXP01, 1, 5, new int[][] {{1, 2, 3, 4}}));
        Path unfinished = batchA.resolve("EXP03-sonar").resolve("seed-7");
        Files.createDirectories(unfinished);
        Files.writeString(unfinished.resolve("train.csv"), "partial");
        Files.createDirectories(batchA.resolve("not-a-slug").resolve("seed-1"));

        ResultsScan scan = ResultsStore.scan(List.of(batchA, out.resolve("nested")));
        assertEquals(List.of("EXP01-sonar/1", "EXP02-salience/1", "EXP02-salience/2"), scan.runs().stream()
                .map(r -> r.result().slug() + "/" + r.result().seed()).toList());
        assertEquals(1, scan.incomplete().size());
        IncompleteRun inc = scan.incomplete().get(0);
        assertEquals(new Configuration(Experiment.EXP03, StateMode.SONAR), inc.configuration());
        assertEquals(7, inc.seed());
        assertTrue(inc.reason().contains("files: train.csv"), inc.reason());
        assertEquals(2, scan.byConfiguration().get(SALIENCE).size());

        // a run folder itself, and the same folder twice, are one run
        assertEquals(1, ResultsStore.scan(List.of(batchA.resolve("EXP02-salience/seed-2"), batchA)).runs().stream()
                .filter(r -> r.result().seed() == 2).count());
    }

    @Test
    void theSameRunCompleteInTwoFoldersIsAnError() {
        ResultsStore.write(out.resolve("a"), SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
        ResultsStore.write(out.resolve("b"), SyntheticRuns.run(SALIENCE, 1, 5, COUNTS));
        ResultsFormatException e = assertThrows(ResultsFormatException.class,
                () -> ResultsStore.scan(List.of(out.resolve("a"), out.resolve("b"))));
        assertTrue(e.getMessage().contains("run EXP02-salience/seed-1 is also complete in"), e.getMessage());
    }

    @Test
    void scanOfAMissingFolderIsAnError() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ResultsStore.scan(List.of(out.resolve("nowhere"))));
        assertEquals("results folder " + out.resolve("nowhere") + ": no such directory", e.getMessage());
    }

    @Test
    void slugsParseBackToTheirConfigurations() {
        for (Configuration c : Configuration.all()) {
            assertEquals(Optional.of(c), ResultsStore.parseSlug(c.slug()));
        }
        assertEquals(Optional.empty(), ResultsStore.parseSlug("EXP01-salience"));
        assertEquals(Optional.empty(), ResultsStore.parseSlug("EXP02-SALIENCE"));
        assertEquals(Optional.empty(), ResultsStore.parseSlug("EXP07-sonar"));
        assertEquals(Optional.empty(), ResultsStore.parseSlug("checkpoints"));
    }
}
