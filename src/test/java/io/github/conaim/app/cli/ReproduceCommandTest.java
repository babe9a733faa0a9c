package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.results.ResultsStore;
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
        int runs = 0;
        for (Profile p : Profile.MAIN_JOB) {
            runs += 5 * p.configurations(Configuration.all()).size(); // task adds focus and sonar-nearest
        }
        assertEquals(14 * 5 * 4 + 6 * 5, runs, "task: EXP02/03/05/06 over focus, EXP01/04 over sonar-nearest");
        assertEquals(runs, lines.size());
        Set<String> jobs = new HashSet<>();
        for (String line : lines) {
            List<String> w = CliRun.words(line);
            assertEquals(List.of("scripts/conaim", "run"), w.subList(0, 2), line);
            // plain reproduce runs the main job's profiles (task, thesis, spec, thesis-code), each into OUT/<profile>
            String profile = w.get(w.indexOf("--profile") + 1);
            assertEquals(out.resolve(profile).toString(), w.get(w.indexOf("--out") + 1), line);
            assertEquals(cfg.toString(), w.get(w.indexOf("--config") + 1), line);
            assertTrue(w.contains("--no-progress"), line);
            jobs.add(profile + ":" + w.get(2) + "-" + w.get(w.indexOf("--mode") + 1) + "/seed-"
                    + w.get(w.indexOf("--seed") + 1));
        }
        Set<String> expected = new HashSet<>();
        for (Profile p : Profile.MAIN_JOB) {
            for (int s = 1; s <= 5; s++) {
                for (Configuration c : p.configurations(Configuration.all())) {
                    expected.add(p.label() + ":" + c.slug() + "/seed-" + s);
                }
            }
        }
        assertEquals(expected, jobs);

        // a printed line runs as it is
        String line = lines.stream().filter(l -> l.contains("run EXP02 --mode salience-sonar --seed 2 --profile task"))
                .findFirst().orElseThrow();
        List<String> w = CliRun.words(line);
        CliRun job = CliRun.of(w.subList(1, w.size()).toArray(new String[0]));
        assertEquals(0, job.exit(), line + ": " + job.err());
        Path run = out.resolve("task").resolve("EXP02-salience-sonar").resolve("seed-2");
        assertTrue(ResultsStore.isComplete(run));
        assertEquals(2, ResultsStore.read(run).train().size());
        assertEquals(List.of(), Profile.TASK.differences(ResultsStore.read(run).config(),
                ResultsStore.read(run).configuration()).stream().filter(d -> !d.startsWith("maxActions")
                        && !d.startsWith("testMaxActions")).toList(), "the job ran with the profile's parameters");
    }

    @Test
    void listJobsOfSeveralProfilesPutEachIntoItsFolder() {
        CliRun r = CliRun.of("reproduce", "--list-jobs", "--profiles", "spec,cst-thesis", "--only", "EXP01", "--seeds",
                "1", "--out", "r");
        assertEquals(0, r.exit(), r.err());
        assertEquals(List.of(
                "scripts/conaim run EXP01 --mode sonar --seed 1 --profile spec --out r/spec --no-progress",
                "scripts/conaim run EXP01 --mode sonar --seed 1 --profile cst-thesis --out r/cst-thesis --no-progress"),
                lines(r.out()));
        CliRun one = CliRun.of("reproduce", "--list-jobs", "--profile", "spec", "--only", "EXP01", "--seeds", "1");
        assertEquals(List.of("scripts/conaim run EXP01 --mode sonar --seed 1 --profile spec --out results/spec"
                + " --no-progress"), lines(one.out()));
        CliRun both = CliRun.of("reproduce", "--list-jobs", "--profile", "spec", "--profiles", "thesis");
        assertEquals(2, both.exit());
        assertEquals("conaim: --profile spec and --profiles: give one of them", both.err().trim());
        CliRun bad = CliRun.of("reproduce", "--list-jobs", "--profiles", "spec,best");
        assertEquals(2, bad.exit());
        assertTrue(bad.err().contains("unknown profile 'best'"), bad.err());
    }

    @Test
    void severalProfilesRunIntoTheirFoldersAndOneSummaryComparesThem() throws IOException {
        Path out = dir.resolve("res");
        Path md = dir.resolve("rep").resolve("summary.md");
        CliRun r = CliRun.of("reproduce", "--profiles", "spec,cst-thesis", "--only", "EXP01", "--seeds", "1",
                "--episodes", "2", "--test-runs", "1", "--out", out.toString(), "--no-progress", "--config",
                RunCommandTest.smallConfig(dir).toString(), "--jobs", "1", "--report", md.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(ResultsStore.isComplete(out.resolve("spec").resolve("EXP01-sonar").resolve("seed-1")));
        assertTrue(ResultsStore.isComplete(out.resolve("cst-thesis").resolve("EXP01-sonar").resolve("seed-1")));
        assertTrue(r.out().contains("wrote " + out.resolve("spec") + " (1 new run)"), r.out());
        assertTrue(r.out().contains("wrote " + dir.resolve("rep").resolve("summary-spec.md") + " and 3 plots in "
                + dir.resolve("rep").resolve("summary-spec")), r.out());
        assertTrue(r.out().contains("wrote " + md + " (the summary of 2 profiles)"), r.out());
        String summary = Files.readString(md);
        assertTrue(summary.startsWith("# Reproduction of the thesis's learning experiments (§7.5): profiles spec,"
                + " cst-thesis\n\n**The thesis's table is not reproduced** under any of these profiles"), summary);
        assertTrue(summary.contains("the best non-attentive agent is **EXP01-sonar** under **"), summary);
        assertTrue(summary.contains("\n\n**Verdict:** closest to the thesis: "), summary);
        assertTrue(summary.contains("| spec | EXP01-sonar | "), "the task table: " + summary);
        assertTrue(summary.contains("Generated by `scripts/conaim reproduce --profiles spec,cst-thesis --only EXP01"
                + " --seeds 1 --episodes 2 --test-runs 1 --out " + out), summary);
        assertTrue(summary.contains("- **spec** — `" + out.resolve("spec") + "`: 1 complete run of 1 of the 14"
                + " configurations; seed 1; 2 training episodes; 1 test run of at most 50 actions; parameters: **not**"
                + " the spec profile's (stored vs the profile's: maxActions: 100 vs 700 (in 1 run); testMaxActions: 50"
                + " vs 3000 (in 1 run)). Details, plots and every run: [summary-spec.md](summary-spec.md)."), summary);
        assertTrue(Files.readString(dir.resolve("rep").resolve("summary-cst-thesis.md"))
                .contains("Part of [summary.md](summary.md)"));

        // report over the results root finds the profile folders and writes the same summary
        Path again = dir.resolve("again.md");
        CliRun rep = CliRun.of("report", "--report", again.toString(), out.toString());
        assertEquals(0, rep.exit(), rep.err());
        assertTrue(rep.err().contains(out + " holds profile folders"), rep.err());
        String merged = Files.readString(again);
        assertTrue(merged.contains("| EXP02 | non-attentive (EXP01) | 261.66 |"), merged);
        assertEquals(summary.substring(summary.indexOf("## Runs compared")),
                merged.substring(merged.indexOf("## Runs compared")).replace("again-", "summary-"));
    }

    @Test
    void listJobsOfAQuickRunCarryItsEpisodes() {
        CliRun r = CliRun.of("reproduce", "--quick", "--list-jobs", "--only", "EXP01,exp4", "--seeds", "2", "--profile",
                "thesis");
        assertEquals(0, r.exit(), r.err());
        String q = " --profile thesis --out results/quick/thesis --episodes 100 --no-progress";
        assertEquals(List.of(
                "scripts/conaim run EXP01 --mode sonar --seed 1" + q,
                "scripts/conaim run EXP04 --mode sonar --seed 1" + q,
                "scripts/conaim run EXP01 --mode sonar --seed 2" + q,
                "scripts/conaim run EXP04 --mode sonar --seed 2" + q),
                lines(r.out()));
    }

    @Test
    void aQuickReproductionWritesItsReport() throws IOException {
        Path out = dir.resolve("quick");
        Path md = dir.resolve("r.md");
        CliRun r = CliRun.of("reproduce", "--quick", "--only", "EXP01", "--episodes", "3", "--test-runs", "1", "--out",
                out.toString(), "--no-progress", "--report", md.toString(), "--profile", "calibrated", "--config",
                RunCommandTest.smallConfig(dir).toString(), "--jobs", "1");
        assertEquals(0, r.exit(), r.err());
        List<String> lines = lines(r.out());
        assertTrue(lines.get(0).startsWith("EXP01-sonar seed 1: "), r.out());
        assertTrue(lines.get(1).startsWith("1 run (0 already complete) in "), r.out());
        assertEquals("wrote " + out.resolve("calibrated") + " (1 new run)", lines.get(2));
        assertEquals("wrote " + md + " and 3 plots in " + dir.resolve("r"), lines.get(3));
        String report = Files.readString(md);
        assertTrue(report.contains("EXP01-sonar"), report);
        assertTrue(java.util.regex.Pattern.compile("# Reproduction of the thesis's learning experiments \\(§7\\.5\\)\n\n"
                + "\\*\\*The thesis's table is not reproduced\\*\\* under this profile [^\n]*\n\n"
                + "\\*\\*Verdict:\\*\\* \\*\\*calibrated\\*\\* \\(runs not made with the profile's parameters\\): 0 of 24 "
                + "pairs in the thesis's order \\(0 measurable\\), RMS \\d+\\.\\d\\d over 2 of 16 cells, C2 not scored, C3 not "
                + "scored\\.\n").matcher(report).lookingAt(), report);
        assertTrue(ResultsStore.isComplete(out.resolve("calibrated").resolve("EXP01-sonar").resolve("seed-1")));

        // again: nothing to run, the report is rewritten
        CliRun again = CliRun.of("reproduce", "--quick", "--only", "EXP01", "--episodes", "3", "--test-runs", "1",
                "--out", out.toString(), "--no-progress", "--report", md.toString(), "--profile", "calibrated", "--config",
                RunCommandTest.smallConfig(dir).toString(), "--jobs", "1");
        assertEquals(0, again.exit(), again.err());
        assertTrue(lines(again.out()).get(0).startsWith("1 run (1 already complete) in "), again.out());
        assertTrue(again.out().contains("1 run: already complete in " + out.resolve("calibrated") + ", skipped"), again.out());
        assertTrue(!again.out().contains("wrote " + out.resolve("calibrated")), again.out());
        assertEquals(List.of("conaim: warning: " + io.github.conaim.experiment.Profile.CALIBRATED.deprecation().orElseThrow()),
                lines(again.err()), "--no-progress: nothing on stderr but the deprecated profile's warning");

        // with progress: the report step tells which configuration's figures it draws, as 'report' does
        java.io.PrintStream console = System.err;
        java.io.ByteArrayOutputStream bar = new java.io.ByteArrayOutputStream();
        System.setErr(new java.io.PrintStream(bar, true, java.nio.charset.StandardCharsets.UTF_8)); // the runs' progress
        CliRun shown;
        try {
            shown = CliRun.of("reproduce", "--quick", "--only", "EXP01", "--episodes", "3", "--test-runs", "1",
                    "--out", out.toString(), "--report", md.toString(), "--profile", "calibrated", "--config",
                    RunCommandTest.smallConfig(dir).toString(), "--jobs", "1");
        } finally {
            System.setErr(console);
        }
        assertEquals(0, shown.exit(), shown.err());
        assertTrue(bar.toString(java.nio.charset.StandardCharsets.UTF_8).startsWith("reproduce: "), bar.toString());
        List<String> drawing = shown.err().lines().filter(l -> l.startsWith("reproduce: "))
                .map(l -> l.replaceAll(", \\S+ so far$", "")).toList();
        assertEquals(List.of("reproduce: r.md: figures of EXP01-sonar (1/1)",
                "reproduce: r.md: figures of the comparisons of state modes (1/1)"), drawing, shown.err());
    }

    @Test
    void byDefaultTheReportGoesUnderTheResultsFolderAndNeverOverTheCommittedDocs() throws IOException {
        Path out = dir.resolve("res");
        byte[] committed = Files.readAllBytes(Path.of(ReproduceCommand.DOCS_REPORT));
        CliRun r = CliRun.of("reproduce", "--only", "EXP01", "--seeds", "1", "--episodes", "3", "--test-runs", "1",
                "--out", out.toString(), "--no-progress", "--config", RunCommandTest.smallConfig(dir).toString(),
                "--jobs", "1", "--profile", "thesis");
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
            {"conaim: --seeds: must be in [1, 1000], got -1", "--seeds", "-1"},
            {"conaim: --seeds: must be in [1, 1000], got 2147483647", "--seeds", "2147483647"},
            {"conaim: unknown experiment 'EXP9'; known: EXP01..EXP06", "--only", "EXP01,EXP9"},
            {"conaim: --episodes must be positive, got 0", "--episodes", "0"},
            {"conaim: --jobs: must be in [1, 256], got 0", "--jobs", "0"},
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
