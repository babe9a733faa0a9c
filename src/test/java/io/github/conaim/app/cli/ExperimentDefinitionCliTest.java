package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A user's experiment defined in JSON runs through {@code run} and {@code sweep}, with no library edit. */
class ExperimentDefinitionCliTest {

    @TempDir
    Path dir;

    private static final String TOUCHY = """
            {"name": "TOUCH01", "scene": "static", "modes": ["sonar-nearest"], "senses": ["sonar", "touch"],
             "baseline": "EXP01"}
            """;

    private Path definition(String name, String text) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, text);
        return f;
    }

    private Path small() throws IOException {
        return definition("small.json", "{\"maxActions\": 20, \"testMaxActions\": 15}");
    }

    @Test
    void aDefinitionFileRunsByItsPathOrByNameWithDefinition() throws IOException {
        Path touchy = definition("touchy.json", TOUCHY);
        String before = Files.readString(touchy);
        Path out = dir.resolve("out");
        CliRun byPath = CliRun.of("run", touchy.toString(), "--episodes", "2", "--test-runs", "1", "--config",
                small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(0, byPath.exit(), byPath.err());
        Path run = out.resolve("TOUCH01-sonar-nearest/seed-1");
        assertTrue(Files.isRegularFile(run.resolve("summary.json")));
        String stored = Files.readString(run.resolve("experiment.json"));
        assertTrue(stored.contains("\"touch\"") && stored.contains("\"baseline\" : \"EXP01\""), stored);
        assertEquals(before, Files.readString(touchy), "the definition is never changed");

        CliRun byName = CliRun.of("run", "TOUCH01", "--definition", touchy.toString(), "--mode", "sonar-sectors",
                "--episodes", "2", "--test-runs", "1", "--config", small().toString(), "--out", out.toString(),
                "--no-progress");
        assertEquals(0, byName.exit(), byName.err());
        assertTrue(Files.isRegularFile(out.resolve("TOUCH01-sonar-sectors/seed-1/summary.json")));

        CliRun report = CliRun.of("report", out.toString(), "--report", dir.resolve("r.md").toString(),
                "--no-progress");
        assertEquals(0, report.exit(), report.err());
        String md = Files.readString(dir.resolve("r.md"));
        assertTrue(md.contains("TOUCH01-sonar-nearest") && md.contains("TOUCH01-sonar-sectors"), md);
    }

    @Test
    void aSweepDesignRunsTheExperimentsItsDefinitionsDefine() throws IOException {
        definition("touchy.json", TOUCHY);
        Path design = definition("design.json", """
                {"name": "own", "base": {"episodes": 2, "maxActions": 20, "testRuns": 1, "testMaxActions": 15},
                 "experiments": ["touchy.json"], "configurations": ["TOUCH01", "EXP01-sonar"], "seeds": [1],
                 "factors": [{"name": "collision", "levels": {"a": {"rewardCollision": 0}, "b": {"rewardCollision": -1}}}]}
                """);
        Path out = dir.resolve("sweep");
        CliRun r = CliRun.of("sweep", design.toString(), "--out", out.toString(), "--jobs", "1");
        assertEquals(0, r.exit(), r.err());
        try (var s = Files.walk(out)) {
            long own = s.filter(p -> p.endsWith("summary.json") && p.toString().contains("TOUCH01-sonar-nearest"))
                    .count();
            assertEquals(2, own, "one run per level of the factor");
        }
    }

    @Test
    void aBadDefinitionIsOneLineNamingTheFileAndField() throws IOException {
        String[][] cases = {
            {"{\"name\": \"X1\", \"sense\": [\"sonar\"]}", "unknown field 'sense'"},
            {"{\"name\": \"X-1\"}", "field 'name'", "'X-1'"},
            {"{\"name\": \"X1\", \"senses\": [\"sonar\", \"smell\"]}", "field 'senses'", "unknown sense 'smell'"},
            {"{\"name\": \"X1\", \"actions\": [\"JUMP\"]}", "field 'actions'", "unknown action 'JUMP'"},
            {"{\"name\": \"X1\", \"modes\": [\"salience\"]}", "mode SALIENCE needs the attention pathway"},
            {"{\"name\": \"X1\", \"attentive\": \"yes\"}", "field 'attentive' must be true or false"},
            {"{\"name\": \"EXP01\"}", "field 'name': two experiments are named EXP01"},
            {"{\"name\": \"X1\", \"baseline\": \"EXP02\"}", "the baseline EXP02 is attentive"},
            {"{\"name\": \"X1\", \"senses\": [\"laser\"]}", "lack sonar"},
            {"{\"name\": \"X1\", \"scene\": \"nowhere.json\"}", "nowhere.json"},
        };
        int k = 0;
        for (String[] c : cases) {
            Path f = definition("bad" + k++ + ".json", c[0]);
            CliRun r = CliRun.of("run", f.toString(), "--episodes", "1", "--test-runs", "0", "--out",
                    dir.resolve("never").toString(), "--no-progress");
            assertEquals(2, r.exit(), c[0] + ": " + r.err() + r.out());
            String e = r.err().strip();
            assertFalse(e.contains("\n"), e);
            assertFalse(e.matches("(?s).*(Exception|\\bat io\\.).*"), e);
            for (int i = 1; i < c.length; i++) {
                assertTrue(e.contains(c[i]), "'" + c[i] + "' in: " + e);
            }
            if (!c[0].contains("nowhere.json")) { // that one names the scene file it cannot find
                assertTrue(e.contains(f.getFileName().toString()), "names the definition: " + e);
            }
            assertEquals(c[0], Files.readString(f), "the input is unchanged");
        }
        assertFalse(Files.exists(dir.resolve("never/X1-sonar/seed-1/summary.json")));
    }

    @Test
    void anotherDefinitionByTheSameNameIsRefusedInAFolderThatHoldsARunOfTheFirst() throws IOException {
        Path touchy = definition("touchy.json", TOUCHY);
        Path out = dir.resolve("out");
        CliRun first = CliRun.of("run", touchy.toString(), "--episodes", "2", "--test-runs", "1", "--config",
                small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(0, first.exit(), first.err());
        Path other = definition("other.json", TOUCHY.replace("\"static\"", "\"dynamic\""));
        CliRun second = CliRun.of("run", other.toString(), "--episodes", "2", "--test-runs", "1", "--config",
                small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(2, second.exit(), second.err() + second.out());
        String e = second.err().strip();
        assertFalse(e.contains("\n"), e);
        assertTrue(e.contains("experiment.json: holds a run of another definition of TOUCH01")
                && e.contains("\"static\"") && e.contains("\"dynamic\""), e);
    }

    @Test
    void anInterruptedRunOfOnesOwnIsListedAsIncompleteAndResumes() throws IOException {
        io.github.conaim.experiment.Experiment touchy = io.github.conaim.experiment.ExperimentJson.parse(TOUCHY, "t");
        io.github.conaim.experiment.ExperimentConfig p = io.github.conaim.experiment.ExperimentConfig.load(small())
                .toBuilder().episodes(4).testRuns(1).checkpointEvery(1).build();
        Path out = dir.resolve("out");
        io.github.conaim.experiment.study.Job job = new io.github.conaim.experiment.study.Job(
                new io.github.conaim.experiment.Configuration(touchy, touchy.modes().get(0)), 1);
        RuntimeException stop = new RuntimeException("interrupted");
        try {
            new io.github.conaim.experiment.study.Reproduction(p, out, false).runJob(job, (j, phase, done, total, m) -> {
                if (done == 2) {
                    throw stop;
                }
            });
        } catch (RuntimeException e) {
            assertEquals(stop, e);
        }
        Path run = out.resolve("TOUCH01-sonar-nearest/seed-1");
        assertFalse(Files.exists(run.resolve("summary.json")), "the run did not finish");
        assertTrue(Files.isRegularFile(run.resolve("experiment.json")), "its definition is there from the start");
        CliRun report = CliRun.of("report", out.toString(), "--report", dir.resolve("r.md").toString(),
                "--no-progress");
        assertEquals(0, report.exit(), report.err());
        String md = Files.readString(dir.resolve("r.md"));
        String missing = md.substring(md.indexOf("## Missing runs"));
        assertTrue(missing.contains("TOUCH01-sonar-nearest"), "the incomplete run is listed: " + missing);

        assertTrue(new io.github.conaim.experiment.study.Reproduction(p, out, true).runJob(job, (j, ph, d, t, m) -> {
        }).resumedFromEpisode() > 0, "it resumes from its checkpoint");
        assertTrue(Files.isRegularFile(run.resolve("summary.json")));
    }

    @Test
    void aSceneFileIsFoundBesideItsDefinition() throws IOException {
        Path folder = Files.createDirectories(dir.resolve("mine"));
        Files.copy(Path.of("scenes", "static.json"), folder.resolve("room.json"));
        Path def = folder.resolve("room-def.json");
        Files.writeString(def, "{\"name\": \"ROOM01\", \"scene\": \"room.json\"}");
        Path out = dir.resolve("out");
        CliRun r = CliRun.of("run", def.toString(), "--episodes", "1", "--test-runs", "1", "--config",
                small().toString(), "--out", out.toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        String stored = Files.readString(out.resolve("ROOM01-sonar/seed-1/experiment.json"));
        assertTrue(stored.contains(folder.resolve("room.json").toAbsolutePath().normalize().toString()), stored);
    }
}
