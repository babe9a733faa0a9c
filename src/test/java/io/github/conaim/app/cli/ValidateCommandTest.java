package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code conaim validate}: files, determinism and exit codes. */
class ValidateCommandTest {

    private static CliRun run(String... args) {
        return CliRun.of(args);
    }

    @Test
    void writesTracesSummaryPlotsAndAReportThatIsTheSameEveryTime(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("out");
        Path report = dir.resolve("docs").resolve("validation.md");
        CliRun r = run("validate", "--seconds", "12", "--direction-scores", "RARITY", "--out", out.toString(),
                "--report", report.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("rarity-ior"), r.out());
        assertTrue(r.out().contains("rarity-no-ior"), r.out());
        for (String f : new String[] {"trace-rarity-ior.csv", "trace-rarity-no-ior.csv", "summary.json",
            "salience-rarity-ior.png", "attentional-rarity-ior.png", "frame-rarity-ior.png", "course.png",
            "salience-rarity-ior.svg", "attentional-rarity-ior.svg", "frame-rarity-ior.svg", "course.svg"}) {
            assertTrue(Files.size(out.resolve(f)) > 100, f);
        }
        assertFalse(Files.exists(out.resolve("salience-rarity-no-ior.png"))); // the control gets no map plots
        // 12 s = 120 cycles: a header and 120 rows
        assertEquals(121, Files.readAllLines(out.resolve("trace-rarity-ior.csv")).size());
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertEquals(2, summary.get("runs").size());
        assertEquals(120, summary.get("runs").get(0).get("cycles").asInt());
        assertTrue(summary.get("runs").get(0).get("ior").asBoolean());
        // the report links the figures copied next to it
        String md = Files.readString(report);
        assertTrue(md.contains("](validation/salience-rarity-ior.png)"), md);
        assertTrue(Files.exists(dir.resolve("docs/validation/course.png")));
        assertTrue(Files.exists(dir.resolve("docs/validation/course.svg")), "the SVGs are copied too");
        assertTrue(md.contains("[![attentional course](validation/course.png)](validation/course.svg)"), md);
        assertTrue(md.contains("scripts/conaim validate --seconds 12 --direction-scores RARITY"), md);
        int switches = summary.get("runs").get(0).get("switches").asInt();
        assertTrue(md.contains("| winner switches | " + switches + " |"), md);

        byte[] first = Files.readAllBytes(report);
        byte[] trace = Files.readAllBytes(out.resolve("trace-rarity-ior.csv"));
        byte[] png = Files.readAllBytes(out.resolve("salience-rarity-ior.png"));
        byte[] svg = Files.readAllBytes(out.resolve("frame-rarity-ior.svg"));
        assertEquals(0, run("validate", "--seconds", "12", "--direction-scores", "rarity", "--out", out.toString(),
                "--report", report.toString()).exit());
        assertArrayEquals(first, Files.readAllBytes(report));
        assertArrayEquals(trace, Files.readAllBytes(out.resolve("trace-rarity-ior.csv")));
        assertArrayEquals(png, Files.readAllBytes(out.resolve("salience-rarity-ior.png")));
        assertArrayEquals(svg, Files.readAllBytes(out.resolve("frame-rarity-ior.svg")));
    }

    @Test
    void aRunTooShortForACourseSaysWhyItsPeakIsUndefinedInsteadOfPrintingNaN(@TempDir Path dir) {
        CliRun r = run("validate", "--seconds", "5", "--direction-score", "RARITY", "--out", dir.resolve("o").toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(!r.out().contains("NaN"), r.out());
        assertTrue(r.out().contains("M peak and trough undefined (no winner's attentional course fits in the run"), r.out());
        List<String> err = r.err().lines().toList();
        assertEquals("conaim: warning: validate --direction-score is deprecated; use --direction-scores", err.get(0));
        assertTrue(err.get(1).startsWith("validate: runs 1-2 of 2 (rarity-ior, then its no-IOR control), "), r.err());
    }

    @Test
    void badArgumentsExitWithTwoAndOneMessage(@TempDir Path dir) {
        CliRun seconds = run("validate", "--seconds", "-3", "--out", dir.toString());
        assertEquals(2, seconds.exit());
        assertTrue(seconds.err().contains("--seconds: must be a positive number, got -3.0"), seconds.err());
        CliRun score = run("validate", "--direction-scores", "SOMETIMES", "--out", dir.toString());
        assertEquals(2, score.exit());
        assertEquals("conaim: --direction-scores: expected one of [AGREEMENT, RARITY, CODE_RARITY] (case-insensitive) but was"
                + " 'SOMETIMES'", score.err().trim());
        CliRun report = run("validate", "--seconds", "1", "--out", dir.toString(), "--report", dir.resolve("r.txt").toString());
        assertEquals(2, report.exit());
        assertTrue(report.err().contains("--report: must name a markdown file"), report.err());
        CliRun scene = run("validate", "--seconds", "1", "--out", dir.toString(), "--scene", "no-such-scene");
        assertEquals(2, scene.exit());
        assertTrue(scene.err().contains("no-such-scene"), scene.err());
        assertFalse(scene.err().contains("\tat "), "no stack trace");
        CliRun notANumber = run("validate", "--seconds", "soon");
        assertEquals(2, notANumber.exit());
    }
}
