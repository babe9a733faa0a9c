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
        assertTrue(r.out().trim().endsWith("wrote " + results + " (1 run)"), r.out());
        String stored = Files.readString(results.resolve("SOUND").resolve("sound-seed-1.json"));

        // again: the complete result is kept, one line says so, exit 0; other parameters are refused
        CliRun again = run("piaget", "run", "sound", "--seeds", "1", "--episodes", "3", "--test-runs", "1", "--out",
                results.toString(), "--no-progress");
        assertEquals(0, again.exit(), again.err());
        assertEquals("1 run: already complete in " + results + ", skipped", again.out().trim());
        assertEquals(stored, Files.readString(results.resolve("SOUND").resolve("sound-seed-1.json")));
        CliRun other = run("piaget", "run", "sound", "--seeds", "1", "--episodes", "4", "--test-runs", "1", "--out",
                results.toString(), "--no-progress");
        assertEquals(2, other.exit(), other.out());
        assertTrue(other.err().startsWith("conaim: " + results.resolve("SOUND").resolve("sound-seed-1.json")
                + ": holds a result made with other parameters (3 training"), other.err());
        CliRun rep = run("piaget", "report", results.toString(), "--report", doc.toString());
        assertEquals(0, rep.exit(), rep.err());
        assertEquals("wrote " + doc + " (from 1 runs in " + results + ")", rep.out().trim());
        String md = Files.readString(doc);
        assertTrue(md.startsWith("# Reproduction: Piagetian experiments"), md);
        assertTrue(md.contains("## SOUND: Look at the source of a sound"), md);

        // by default the report stays in the results folder; the old option names still work
        CliRun byDefault = run("piaget", "report", results.toString());
        assertEquals(0, byDefault.exit(), byDefault.err());
        assertEquals(md, Files.readString(results.resolve(PiagetCommand.REPORT_NAME)));
        Path old = dir.resolve("old.md");
        CliRun deprecated = run("piaget", "report", "--results", results.toString(), "--output", old.toString());
        assertEquals(0, deprecated.exit(), deprecated.err());
        assertEquals(md, Files.readString(old));
        assertTrue(deprecated.err().contains("--output FILE is deprecated; use --report FILE"), deprecated.err());
    }

    @Test
    void badArgumentsExitWithTwo(@TempDir Path dir) {
        CliRun r = run("piaget", "run", "JUGGLE");
        assertEquals(2, r.exit());
        assertEquals("conaim: unknown Piagetian experiment 'JUGGLE' (TOUCH, SOUND or TRACK)", r.err().trim());
        assertEquals(2, run("piaget", "run", "TOUCH", "--seeds", "0").exit());
        CliRun rep = run("piaget", "report", dir.resolve("missing").toString());
        assertEquals(2, rep.exit());
        assertTrue(rep.err().contains("no such results folder"), rep.err());
    }

    @Test
    void withoutASubcommandItPrintsTheUsageAndExits2() {
        CliRun r = run("piaget");
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("Usage: conaim piaget"), r.err());
    }

    @Test
    void helpListsTheSubcommands() {
        CliRun r = run("piaget", "--help");
        assertEquals(0, r.exit());
        assertTrue(r.out().contains("run") && r.out().contains("report"), r.out());
    }
}
