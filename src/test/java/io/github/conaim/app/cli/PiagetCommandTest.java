package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code conaim piaget run|report}: results, report and exit codes. */
class PiagetCommandTest {

    private static CliRun run(String... args) {
        return CliRun.of(args);
    }

    @Test
    void runThenReport(@TempDir Path dir) throws Exception {
        Path results = dir.resolve("r");
        CliRun r = run("piaget", "run", "sound", "--seeds", "1", "--episodes", "3", "--test-episodes", "1",
                "--out", results.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().startsWith("SOUND sound seed 1: random "), r.out());
        assertTrue(Files.exists(results.resolve("SOUND").resolve("sound-seed-1.json")));
        Path doc = dir.resolve("doc.md");
        CliRun rep = run("piaget", "report", "--results", results.toString(), "--output", doc.toString());
        assertEquals(0, rep.exit(), rep.err());
        String md = Files.readString(doc);
        assertTrue(md.startsWith("# Reproduction: Piagetian experiments"), md);
        assertTrue(md.contains("## SOUND: Look at the source of a sound"), md);
    }

    @Test
    void badArgumentsExitWithTwo(@TempDir Path dir) {
        CliRun r = run("piaget", "run", "JUGGLE");
        assertEquals(2, r.exit());
        assertEquals("conaim: unknown Piagetian experiment 'JUGGLE' (TOUCH, SOUND or TRACK)", r.err().trim());
        assertEquals(2, run("piaget", "run", "TOUCH", "--seeds", "0").exit());
        CliRun rep = run("piaget", "report", "--results", dir.resolve("missing").toString());
        assertEquals(2, rep.exit());
        assertTrue(rep.err().contains("no such results folder"), rep.err());
    }

    @Test
    void helpListsTheSubcommands() {
        CliRun r = run("piaget", "--help");
        assertEquals(0, r.exit());
        assertTrue(r.out().contains("run") && r.out().contains("report"), r.out());
    }
}
