package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.ResultsFormatException;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunIdentity;
import io.github.conaim.experiment.run.SceneDigest;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A completed run folder records the scene it simulated ({@code identity.json}, beside the
 * unchanged {@code summary.json} and {@code config.json}); {@code run}, {@code reproduce} and
 * {@code report} refuse a run made on another scene, and {@code report} refuses a folder whose
 * files state different runs, each in one line naming the file, the field and both values (exit 2),
 * without changing a file. A folder of an earlier version, without {@code identity.json}, still
 * loads.
 */
class RunFolderIdentityTest {

    private static final String OTHER_DIGEST = "0123456789abcdef".repeat(4);

    @TempDir
    Path dir;
    private Path out;
    private Path run;
    private String[] args;

    @BeforeEach
    void aSmallRun() throws IOException {
        out = dir.resolve("results");
        args = new String[] {"run", "EXP01", "--episodes", "2", "--test-runs", "1", "--out", out.toString(),
            "--no-progress", "--config", RunCommandTest.smallConfig(dir).toString()};
        CliRun r = CliRun.of(args);
        assertEquals(0, r.exit(), r.err());
        run = out.resolve("EXP01-sonar-nearest").resolve("seed-1");
    }

    private Map<Path, byte[]> files() throws IOException {
        Map<Path, byte[]> m = new LinkedHashMap<>();
        try (Stream<Path> s = Files.walk(out)) {
            for (Path p : s.filter(Files::isRegularFile).sorted().toList()) {
                m.put(p, Files.readAllBytes(p));
            }
        }
        return m;
    }

    private void assertUnchanged(Map<Path, byte[]> before) throws IOException {
        Map<Path, byte[]> after = files();
        assertEquals(before.keySet(), after.keySet());
        for (Path p : before.keySet()) {
            assertArrayEquals(before.get(p), after.get(p), p.toString());
        }
    }

    private CliRun report() {
        return CliRun.of("report", "--no-progress", "--report", dir.resolve("r.md").toString(), out.toString());
    }

    @Test
    void aRunFolderRecordsTheSceneBesideItsUnchangedFiles() throws IOException {
        RunIdentity id = RunIdentity.read(run).orElseThrow();
        String scene = Experiment.EXP01.scene();
        assertEquals(new RunIdentity("EXP01-sonar-nearest", 1, scene, SceneDigest.of(new SceneLoader().loadStandard(scene))),
                id);
        assertEquals(id.toJson(), Files.readString(run.resolve(RunIdentity.FILE)));
        for (String f : List.of(ResultsStore.SUMMARY, ResultsStore.CONFIG)) {
            assertFalse(Files.readString(run.resolve(f)).contains("scene"), f + " is as before");
        }
        CliRun again = CliRun.of(args);
        assertEquals(0, again.exit(), again.err());
        assertEquals("EXP01-sonar-nearest/seed-1: already complete in " + run + ", skipped", again.out().trim());
    }

    @Test
    void aRunMadeOnAnotherSceneIsRefusedByRunAndReportNamingTheFileTheFieldAndBothDigests() throws IOException {
        Path file = run.resolve(RunIdentity.FILE);
        String now = RunIdentity.read(run).orElseThrow().sceneDigest();
        Files.writeString(file, Files.readString(file).replace(now, OTHER_DIGEST));
        Map<Path, byte[]> before = files();
        String scene = Experiment.EXP01.scene();
        String line = file + ": the run was made on another scene (field 'sceneDigest': stored " + OTHER_DIGEST
                + " (scene " + scene + "), now " + now + " (scene " + scene + "))";

        CliRun r = CliRun.of(args);
        assertEquals(2, r.exit(), r.err());
        assertEquals("conaim: " + line + "; use another output folder, or remove this one to run again",
                r.err().trim());
        CliRun rep = report();
        assertEquals(2, rep.exit(), rep.err());
        assertEquals("conaim: " + line + "; the report draws today's scene, so report this run with the version that"
                + " made it", rep.err().trim());
        assertUnchanged(before);
        assertFalse(Files.exists(dir.resolve("r.md")));
    }

    @Test
    void aFolderOfAnEarlierVersionWithoutIdentityStillLoads() throws IOException {
        // a folder of before identities: no identity.json, and no checkpoint that records its run
        Files.delete(run.resolve(RunIdentity.FILE));
        try (java.util.stream.Stream<Path> s = Files.walk(run.resolve("checkpoint"))) {
            for (Path p : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
        assertTrue(RunIdentity.read(run).isEmpty());
        assertEquals(2, ResultsStore.read(run).train().size());
        CliRun again = CliRun.of(args);
        assertEquals(0, again.exit(), again.err());
        assertTrue(again.out().contains("already complete") && again.out().contains("made before run folders recorded"
                + " their identity"), again.out());
        CliRun rep = report();
        assertEquals(0, rep.exit(), rep.err());
        assertTrue(rep.err().contains("note: 1 run folder made before run folders recorded their identity"), rep.err());
    }

    @Test
    void reportRefusesAConfigThatDisagreesWithTheSummary() throws IOException {
        Path config = run.resolve(ResultsStore.CONFIG);
        Files.writeString(config, Files.readString(config).replace("\"episodes\" : 2,", "\"episodes\" : 5,"));
        Map<Path, byte[]> before = files();
        CliRun rep = report();
        assertEquals(2, rep.exit(), rep.err());
        assertEquals("conaim: " + config + ": field 'episodes' is 5, but summary.json field 'episodes' says 2: the"
                + " files are of different runs", rep.err().trim());
        assertFalse(rep.err().contains("Exception"), rep.err());
        assertUnchanged(before);

        Files.writeString(config, Files.readString(config).replace("\"episodes\" : 5,", "\"episodes\" : 2,")
                .replace("\"testRuns\" : 1,", "\"testRuns\" : 3,"));
        rep = report();
        assertEquals(2, rep.exit(), rep.err());
        assertEquals("conaim: " + config + ": field 'testRuns' is 3, but summary.json field 'testRuns' says 1: the"
                + " files are of different runs", rep.err().trim());
    }

    @Test
    void reportRefusesAnIdentityOfAnotherSeedOrConfiguration() throws IOException {
        Path file = run.resolve(RunIdentity.FILE);
        String text = Files.readString(file);
        Files.writeString(file, text.replace("\"seed\" : 1,", "\"seed\" : 7,"));
        CliRun rep = report();
        assertEquals(2, rep.exit(), rep.err());
        assertEquals("conaim: " + file + ": field 'seed' is 7, but summary.json field 'seed' says 1: the files are of"
                + " different runs", rep.err().trim());
        Files.writeString(file, text.replace("\"EXP01-sonar-nearest\"", "\"EXP02-sonar\""));
        rep = report();
        assertEquals(2, rep.exit(), rep.err());
        assertEquals("conaim: " + file + ": field 'slug' is \"EXP02-sonar\", but summary.json field 'slug' says"
                + " \"EXP01-sonar-nearest\": the files are of different runs", rep.err().trim());
        Files.writeString(file, text.replace("\"sceneDigest\" : \"", "\"sceneDigest\" : \"x"));
        ResultsFormatException e = org.junit.jupiter.api.Assertions.assertThrows(ResultsFormatException.class,
                () -> ResultsStore.read(run));
        assertTrue(e.getMessage().startsWith(file + ": field 'sceneDigest' must be 64 lower-case hex digits, got \"x"),
                e.getMessage());
    }
}
