package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReportCommandTest {

    private static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);

    @TempDir
    Path dir;

    private static CliRun run(String... args) {
        return CliRun.of(args);
    }

    /** Stores a run as {@code run} does, with its identity. */
    private static Path store(Path out, RunResult r) {
        return ResultsStore.write(out, r, io.github.conaim.experiment.results.RunIdentity.of(r.configuration(), r.seed(),
                r.configuration().experiment().loadScene()));
    }

    /** A small EXP01 run: 12 training episodes, one test run that turned 7 times. */
    private static RunResult exp01(long seed) {
        List<EpisodeMetrics> train = new ArrayList<>();
        for (int e = 0; e < 12; e++) {
            train.add(new EpisodeMetrics("train", e, e, 10 + e, e % 2 == 0, 0.5, 3, 4, new int[] {5 + e, 2, 2, 1}));
        }
        List<EpisodeMetrics> test = List.of(new EpisodeMetrics("test", 0, 30, 40, false, 2, 9, 8,
                new int[] {30, 4, 3, 3}));
        List<TimedPose> path = List.of(TimedPose.of(0, 1, 1, 0), TimedPose.of(100, 1.2, 1.1, 0.3),
                TimedPose.of(200, 1.5, 1.4, 0.6));
        return new RunResult(EXP01, seed, ExperimentConfig.defaults().toBuilder().episodes(12).testRuns(1).build(),
                RunResult.actionNames(EXP01.experiment()
                .actions()), train, test, List.of(path), List.of(), 3.0, 4000);
    }

    @Test
    void writesTheReportOfMergedFolders() throws IOException {
        store(dir.resolve("a"), exp01(1));
        store(dir.resolve("b"), exp01(2));
        Path md = dir.resolve("docs").resolve("reproduction.md");
        CliRun r = run("report", "--report", md.toString(), dir.resolve("a").toString(), dir.resolve("b").toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().startsWith("wrote " + md + " and "), r.out());
        assertTrue(r.out().contains("(from 2 complete runs of 1 configuration, 0 incomplete)"), r.out());
        // progress on stderr: one line per configuration's figures, then the comparisons
        assertEquals(List.of("report: reproduction.md: figures of EXP01-sonar (1/1)",
                "report: reproduction.md: figures of the comparisons of state modes (1/1)"),
                r.err().lines().map(l -> l.replaceAll(", \\S+ so far$", "")).toList(), r.err());
        String text = Files.readString(md);
        // both seeds turned 4 + 3 = 7 times in their test run
        assertTrue(text.contains("| EXP02 | non-attentive | EXP01-sonar | TURN_LEFT+TURN_RIGHT | 2 | 7.00 ± 0.00 "
                + "| 261.66 | 0.027 |"), text);
        assertTrue(Files.isRegularFile(dir.resolve("docs").resolve("reproduction").resolve("EXP01-sonar-reward.png")));
    }

    @Test
    void aMissingFolderExitsWith2() {
        CliRun r = run("report", "--report", dir.resolve("r.md").toString(), dir.resolve("nowhere").toString());
        assertEquals(2, r.exit());
        assertEquals("conaim: results folder " + dir.resolve("nowhere") + ": no such directory", r.err().trim());
    }

    @Test
    void aFolderWithoutRunsExitsWith2() throws IOException {
        Files.createDirectories(dir.resolve("empty"));
        CliRun r = run("report", "--report", dir.resolve("r.md").toString(), dir.resolve("empty").toString());
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("no run folders (<slug>/seed-<n>"), r.err());
        assertTrue(!Files.exists(dir.resolve("r.md")));
    }

    @Test
    void aCorruptSummaryExitsWith2NamingTheFile() throws IOException {
        Path run = store(dir.resolve("a"), exp01(1));
        Files.writeString(run.resolve("summary.json"), "{\"formatVersion\": 1, ");
        CliRun r = run("report", "--report", dir.resolve("r.md").toString(), dir.resolve("a").toString());
        assertEquals(2, r.exit());
        assertTrue(r.err().startsWith("conaim: " + run.resolve("summary.json") + ": not valid JSON"), r.err());
        assertTrue(!r.err().contains("\tat "), "no stack trace");
    }

    @Test
    void theDeprecatedOutStillNamesTheReportAndUpdateDocsExcludesReport() throws IOException {
        store(dir.resolve("a"), exp01(1));
        Path md = dir.resolve("old.md");
        CliRun r = run("report", "--out", md.toString(), dir.resolve("a").toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        assertTrue(Files.isRegularFile(md));
        assertEquals("conaim: warning: report --out FILE is deprecated; use --report FILE", r.err().trim());
        CliRun both = run("report", "--report", md.toString(), "--update-docs", dir.resolve("a").toString());
        assertEquals(2, both.exit());
        assertEquals("conaim: --report " + md + " and --update-docs: give one of them", both.err().trim());
    }

    @Test
    void foldersOfSeveralProfilesGiveASummaryAndAReportEach() throws IOException {
        // named after profiles; and one of no profile's parameters, named after its folder
        store(dir.resolve("spec"), exp01(1));
        store(dir.resolve("calibrated"), exp01(1));
        RunResult r = exp01(1);
        ExperimentConfig other = r.config().toBuilder().gamma(0.5).build();
        ResultsStore.write(dir.resolve("custom"), new RunResult(EXP01, 1, other, r.actionNames(), r.train(), r.test(),
                r.testTrajectories(), r.attention(), 3.0, 4000));
        Path md = dir.resolve("out").resolve("reproduction.md");
        CliRun c = run("report", "--report", md.toString(), dir.resolve("spec").toString(),
                dir.resolve("calibrated").toString(), dir.resolve("custom").toString());
        assertEquals(0, c.exit(), c.err());
        assertTrue(c.out().contains("wrote " + md + " (the summary of 3 profiles: spec, calibrated, custom)"), c.out());
        assertTrue(c.out().contains("wrote " + dir.resolve("out").resolve("reproduction-custom.md") + " and "), c.out());
        String text = Files.readString(md);
        assertTrue(text.contains("- **custom** — `" + dir.resolve("custom") + "`: 1 complete run"), text);
        assertTrue(text.contains("parameters: no profile's"), text);
        // the calibrated folder holds SPEC parameters: the verdict says so
        assertTrue(text.lines().filter(l -> l.startsWith("**Verdict:**")).findFirst().orElseThrow()
                .contains("calibrated (runs not made with the profile's parameters): "), text);
        assertTrue(text.contains("| EXP02 | non-attentive (EXP01) | 261.66 | 7.00 | 7.00 | 7.00 | 7.00 | 7.00 | 7.00 |"),
                text);
        assertTrue(Files.readString(dir.resolve("out").resolve("reproduction-spec.md"))
                .contains("| EXP02 | non-attentive | EXP01-sonar | TURN_LEFT+TURN_RIGHT | 1 | 7.00 "));
    }

    @Test
    void noFolderIsAUsageError() {
        CliRun r = run("report");
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("RESULTS_DIR"), r.err());
    }
}
