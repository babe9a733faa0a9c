package io.github.conaim.experiment.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.ExperimentConfig;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CheckpointTest {

    @TempDir
    Path dir;

    private static final String CONFIG = ExperimentConfig.defaults().toJson();
    private static final Checkpoint.Identity MINE = new Checkpoint.Identity(3, "EXP02-salience", "abc123");

    private Checkpoint write(int next, String q) throws IOException {
        return Checkpoint.write(dir, next, -42L, 1234L, 5678L, CONFIG, MINE, f -> Files.writeString(f, q),
                "metrics of " + next + "\n");
    }

    private String readError() {
        return assertThrows(IllegalArgumentException.class, () -> Checkpoint.read(dir)).getMessage();
    }

    private void editMarker(String from, String to) throws IOException {
        Path m = dir.resolve(Checkpoint.MARKER);
        String text = Files.readString(m);
        assertTrue(text.contains(from), text);
        Files.writeString(m, text.replace(from, to));
    }

    @Test
    void whatIsWrittenIsReadBack() throws IOException {
        Checkpoint w = write(50, "table");
        Checkpoint r = Checkpoint.read(dir);
        assertEquals(w.qFile(), r.qFile());
        assertEquals(50, r.nextEpisode());
        assertEquals(-42L, r.learnerState());
        assertEquals(1234L, r.clockMs());
        assertEquals(5678L, r.totalCycles());
        assertEquals("qtable-000050.bin", r.qFile());
        assertEquals("train-000050.csv", r.metricsFile());
        assertEquals("table", Files.readString(dir.resolve(r.qFile())));
        assertEquals("metrics of 50\n", Files.readString(dir.resolve(r.metricsFile())));
        assertEquals(ExperimentConfig.defaults().toJson(), ExperimentConfig.parse(r.configJson(), "c").toJson());
    }

    @Test
    void aFolderWithoutACheckpointHasNone() {
        assertNull(Checkpoint.read(dir));
        assertNull(Checkpoint.read(dir.resolve("not-there")));
    }

    @Test
    void aNewCheckpointRemovesTheFilesOfOlderOnesOnly() throws IOException {
        write(50, "old");
        Files.writeString(dir.resolve("notes.txt"), "mine");
        write(100, "new");
        assertFalse(Files.exists(dir.resolve("qtable-000050.bin")));
        assertFalse(Files.exists(dir.resolve("train-000050.csv")));
        assertEquals("new", Files.readString(dir.resolve("qtable-000100.bin")));
        assertTrue(Files.exists(dir.resolve("train-000100.csv")));
        assertEquals("mine", Files.readString(dir.resolve("notes.txt")));
        assertEquals(100, Checkpoint.read(dir).nextEpisode());
    }

    @Test
    void aCheckpointNamingAMissingFileIsAClearError() throws IOException {
        write(50, "t");
        Files.delete(dir.resolve("qtable-000050.bin"));
        assertEquals(dir.resolve(Checkpoint.MARKER) + ": names qtable-000050.bin, which is missing", readError());
    }

    @Test
    void anotherFormatVersionIsRefused() throws IOException {
        write(50, "t");
        editMarker("\"version\" : 1", "\"version\" : 2");
        assertEquals(dir.resolve(Checkpoint.MARKER) + ": checkpoint format version 2, this build reads 1", readError());
    }

    @Test
    void missingOrMistypedFieldsAreNamed() throws IOException {
        write(50, "t");
        editMarker("\"clockMs\"", "\"clock\"");
        assertEquals(dir.resolve(Checkpoint.MARKER) + ": missing field 'clockMs'", readError());
        write(50, "t");
        editMarker("\"nextEpisode\" : 50", "\"nextEpisode\" : \"fifty\"");
        assertEquals(dir.resolve(Checkpoint.MARKER) + ": field 'nextEpisode' must be a non-negative integer, got"
                + " \"fifty\"", readError());
        write(50, "t");
        editMarker("\"qtable-000050.bin\"", "\"../elsewhere.bin\"");
        assertTrue(readError().startsWith(dir.resolve(Checkpoint.MARKER) + ": field 'qFile' must name a file in"));
    }

    @Test
    void anUnreadableMarkerIsNamed() throws IOException {
        Files.writeString(dir.resolve(Checkpoint.MARKER), "{ not json");
        assertTrue(readError().startsWith(dir.resolve(Checkpoint.MARKER) + ": unreadable checkpoint:"));
    }

    @Test
    void aChangedFileOrCounterIsRefusedNamingTheFile() throws IOException {
        write(50, "table");
        Path metrics = dir.resolve("train-000050.csv");
        Files.writeString(metrics, "metrics of 51\n"); // one digit
        assertTrue(readError().startsWith(metrics + ": its content changed since the checkpoint was written"
                + " (SHA-256 differs from digest-000050.json)"), readError());

        write(50, "table");
        Files.writeString(dir.resolve("qtable-000050.bin"), "tablf");
        assertTrue(readError().startsWith(dir.resolve("qtable-000050.bin") + ": its content changed"), readError());

        write(50, "table");
        editMarker("\"learnerState\" : -42", "\"learnerState\" : -41");
        assertTrue(readError().startsWith(dir.resolve(Checkpoint.MARKER) + ": its content changed"), readError());

        write(50, "table");
        editMarker("\"totalCycles\" : 5678", "\"totalCycles\" : 1");
        assertTrue(readError().startsWith(dir.resolve(Checkpoint.MARKER) + ": its content changed"), readError());
    }

    @Test
    void aCheckpointWithoutDigestsIsRefusedWithWhatToDo() throws IOException {
        write(50, "table");
        Files.delete(dir.resolve(Checkpoint.digestFile(50)));
        assertEquals(dir.resolve(Checkpoint.MARKER) + ": no digest file digest-000050.json for it (a checkpoint of an"
                + " older build, or its episode count was changed); remove " + dir + " to train that run again",
                readError());
    }

    @Test
    void onlyTheLatestDigestFileIsKept() throws IOException {
        write(50, "a");
        write(100, "b");
        assertFalse(Files.exists(dir.resolve("digest-000050.json")));
        assertTrue(Files.exists(dir.resolve("digest-000100.json")));
        assertEquals(100, Checkpoint.read(dir).nextEpisode());
    }

    @Test
    void aCheckpointResumesOnlyTheRunThatWroteIt() throws IOException {
        write(50, "table");
        assertEquals(MINE, Checkpoint.read(dir, MINE).identity());
        String seed = assertThrows(IllegalArgumentException.class,
                () -> Checkpoint.read(dir, new Checkpoint.Identity(4, "EXP02-salience", "abc123"))).getMessage();
        assertEquals(dir + ": the checkpoint belongs to another run (field 'seed': checkpoint 3, this run 4); a"
                + " checkpoint resumes only the run that wrote it: remove " + dir + " to train this run from the start",
                seed);
        String slug = assertThrows(IllegalArgumentException.class,
                () -> Checkpoint.read(dir, new Checkpoint.Identity(3, "EXP02-sonar", "abc123"))).getMessage();
        assertTrue(slug.contains("(field 'configuration': checkpoint EXP02-salience, this run EXP02-sonar)"), slug);
        String scene = assertThrows(IllegalArgumentException.class,
                () -> Checkpoint.read(dir, new Checkpoint.Identity(3, "EXP02-salience", "def456"))).getMessage();
        assertTrue(scene.contains("(field 'scene': checkpoint digest abc123, this run digest def456)"), scene);
    }

    @Test
    void aForgedFileWithItsPlainDigestIsRefused() throws IOException {
        write(50, "table");
        Path metrics = dir.resolve("train-000050.csv");
        Files.writeString(metrics, "forged metrics\n");
        Path digests = dir.resolve(Checkpoint.digestFile(50));
        String text = Files.readString(digests);
        int at = text.indexOf("\"train-000050.csv\" : \"") + "\"train-000050.csv\" : \"".length();
        String old = text.substring(at, text.indexOf('"', at));
        Files.writeString(digests, text.replace(old, io.github.conaim.core.io.Digests.sha256(metrics)));
        assertTrue(readError().startsWith(metrics + ": its content changed"), readError());
        // moving the checkpoint to another seed by editing its digest file breaks every keyed digest
        write(50, "table");
        Files.writeString(digests, Files.readString(digests).replace("\"seed\" : 3", "\"seed\" : 4"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> Checkpoint.read(dir, new Checkpoint.Identity(4, "EXP02-salience", "abc123"))).getMessage()
                .contains("its content changed"));
    }

    @Test
    void aCheckpointWithoutAnIdentityIsAnOlderBuildsAndRefused() throws IOException {
        write(50, "table");
        Path digests = dir.resolve(Checkpoint.digestFile(50));
        String text = Files.readString(digests).replaceAll("(?m)^  \"(seed|configuration|scene)\" : [^\n]*\n", "");
        Files.writeString(digests, text);
        assertEquals(digests + ": records no seed, configuration or scene (a checkpoint of an older build); remove "
                + dir + " to train that run again", readError());
    }
}
