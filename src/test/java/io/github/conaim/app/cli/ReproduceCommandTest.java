package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ResultsStore;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReproduceCommandTest {

    @TempDir
    Path dir;

    private static List<String> lines(String text) {
        List<String> out = new ArrayList<>();
        for (String l : text.split("\n")) {
            if (!l.isBlank()) {
                out.add(l);
            }
        }
        return out;
    }

    @Test
    void listJobsPrintsOneRunnableCommandPerConfigurationAndSeed() throws IOException {
        Path out = dir.resolve("batch");
        Path cfg = RunCommandTest.smallConfig(dir);
        CliRun r = CliRun.of("reproduce", "--list-jobs", "--out", out.toString(), "--config", cfg.toString(),
                "--episodes", "2", "--test-runs", "1");
        assertEquals(0, r.exit(), r.err());
        List<String> lines = lines(r.out());
        assertEquals(14 * 5, lines.size());
        Set<String> jobs = new HashSet<>();
        for (String line : lines) {
            List<String> w = CliRun.words(line);
            assertEquals(List.of("scripts/conaim", "run"), w.subList(0, 2), line);
            assertEquals(out.toString(), w.get(w.indexOf("--out") + 1), line);
            assertEquals(cfg.toString(), w.get(w.indexOf("--config") + 1), line);
            assertTrue(w.contains("--no-progress"), line);
            jobs.add(w.get(2) + "-" + w.get(w.indexOf("--mode") + 1) + "/seed-" + w.get(w.indexOf("--seed") + 1));
        }
        Set<String> expected = new HashSet<>();
        for (int s = 1; s <= 5; s++) {
            for (Configuration c : Configuration.all()) {
                expected.add(c.slug() + "/seed-" + s);
            }
        }
        assertEquals(expected, jobs);

        // a printed line runs as it is
        String line = lines.stream().filter(l -> l.contains("run EXP02 --mode salience-sonar --seed 2")).findFirst()
                .orElseThrow();
        List<String> w = CliRun.words(line);
        CliRun job = CliRun.of(w.subList(1, w.size()).toArray(new String[0]));
        assertEquals(0, job.exit(), line + ": " + job.err());
        assertTrue(ResultsStore.isComplete(out.resolve("EXP02-salience-sonar").resolve("seed-2")));
        assertEquals(2, ResultsStore.read(out.resolve("EXP02-salience-sonar").resolve("seed-2")).train().size());
    }

    @Test
    void listJobsOfAQuickRunCarryItsEpisodes() {
        CliRun r = CliRun.of("reproduce", "--quick", "--list-jobs", "--only", "EXP01,exp4", "--seeds", "2");
        assertEquals(0, r.exit(), r.err());
        assertEquals(List.of(
                "scripts/conaim run EXP01 --mode sonar --seed 1 --out results/quick --episodes 100 --no-progress",
                "scripts/conaim run EXP04 --mode sonar --seed 1 --out results/quick --episodes 100 --no-progress",
                "scripts/conaim run EXP01 --mode sonar --seed 2 --out results/quick --episodes 100 --no-progress",
                "scripts/conaim run EXP04 --mode sonar --seed 2 --out results/quick --episodes 100 --no-progress"),
                lines(r.out()));
    }

    @Test
    void aQuickReproductionWritesItsReport() throws IOException {
        Path out = dir.resolve("quick");
        Path md = dir.resolve("r.md");
        CliRun r = CliRun.of("reproduce", "--quick", "--only", "EXP01", "--episodes", "3", "--test-runs", "1", "--out",
                out.toString(), "--no-progress", "--report", md.toString(), "--config",
                RunCommandTest.smallConfig(dir).toString(), "--jobs", "1");
        assertEquals(0, r.exit(), r.err());
        List<String> lines = lines(r.out());
        assertTrue(lines.get(0).startsWith("EXP01-sonar seed 1: "), r.out());
        assertTrue(lines.get(1).startsWith("1 runs (0 already complete) in "), r.out());
        assertEquals("wrote " + out + " (1 runs)", lines.get(2));
        assertEquals("wrote " + md + " and 3 plots in " + dir.resolve("r"), lines.get(3));
        String report = Files.readString(md);
        assertTrue(report.contains("EXP01-sonar"), report);
        assertTrue(ResultsStore.isComplete(out.resolve("EXP01-sonar").resolve("seed-1")));

        // again: nothing to run, the report is rewritten
        CliRun again = CliRun.of("reproduce", "--quick", "--only", "EXP01", "--episodes", "3", "--test-runs", "1",
                "--out", out.toString(), "--no-progress", "--report", md.toString(), "--config",
                RunCommandTest.smallConfig(dir).toString(), "--jobs", "1");
        assertEquals(0, again.exit(), again.err());
        assertTrue(lines(again.out()).get(0).startsWith("1 runs (1 already complete) in "), again.out());
    }

    @Test
    void byDefaultTheReportGoesUnderTheResultsFolderAndNeverOverTheCommittedDocs() throws IOException {
        Path out = dir.resolve("res");
        byte[] committed = Files.readAllBytes(Path.of(ReproduceCommand.DOCS_REPORT));
        CliRun r = CliRun.of("reproduce", "--only", "EXP01", "--seeds", "1", "--episodes", "3", "--test-runs", "1",
                "--out", out.toString(), "--no-progress", "--config", RunCommandTest.smallConfig(dir).toString(),
                "--jobs", "1");
        assertEquals(0, r.exit(), r.err());
        assertTrue(Files.isRegularFile(out.resolve("reproduction.md")));
        assertTrue(Files.isRegularFile(out.resolve("reproduction").resolve("EXP01-sonar-reward.png")));
        assertTrue(r.out().contains("wrote " + out.resolve("reproduction.md") + " and "), r.out());
        assertArrayEquals(committed, Files.readAllBytes(Path.of(ReproduceCommand.DOCS_REPORT)));

        CliRun both = CliRun.of("reproduce", "--out", out.toString(), "--report", "x.md", "--update-docs");
        assertEquals(2, both.exit());
        assertEquals("conaim: --report x.md and --update-docs: give one of them", both.err().trim());
    }

    @Test
    void badArgumentsExitWith2AndSayWhy() throws IOException {
        String out = dir.resolve("never").toString();
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"episodes\": \"many\"}");
        String[][] cases = {
            {"conaim: --seeds must be positive, got -1", "--seeds", "-1"},
            {"conaim: unknown experiment 'EXP9'; known: EXP01..EXP06", "--only", "EXP01,EXP9"},
            {"conaim: --episodes must be positive, got 0", "--episodes", "0"},
            {"conaim: --jobs must be positive, got 0", "--jobs", "0"},
            {"conaim: --first-seed must not be negative, got -2", "--first-seed", "-2"},
            {"conaim: " + bad + ": field 'episodes': expected an integer, got \"many\"", "--config", bad.toString()},
        };
        for (String[] c : cases) {
            List<String> args = new ArrayList<>(List.of("reproduce", "--out", out, "--no-progress", "--no-report"));
            args.addAll(List.of(c).subList(1, c.length));
            CliRun r = CliRun.of(args.toArray(new String[0]));
            assertEquals(2, r.exit(), args + ": " + r.err());
            assertEquals(c[0], r.err().trim(), args.toString());
        }
        CliRun unknown = CliRun.of("reproduce", "--sedes", "2");
        assertEquals(2, unknown.exit());
        assertTrue(unknown.err().toLowerCase(Locale.ROOT).contains("unknown options: '--sedes'"), unknown.err());
        assertTrue(Files.notExists(Path.of(out)), "nothing was run");
    }
}
