package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.study.ProfileComparison;
import io.github.conaim.experiment.study.ProfileComparison.RunSet;
import io.github.conaim.experiment.study.ProfileComparison.Scored;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredRun;
import io.github.conaim.experiment.results.SyntheticRuns;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The profiles' summary over synthetic runs whose numbers are chosen so that every score can be
 * worked out by hand: 3 seeds of 2 test runs for each of the 14 configurations, in two sets.
 *
 * <ul>
 *   <li>{@code good}: each row's cells in the thesis's order, every seed the same count but
 *       EXP02-salience's (seeds 110, 140, 170); EXP01's test runs last the full 3000 actions;</li>
 *   <li>{@code spec}: every count 10 but EXP02-sonar's, 20.</li>
 * </ul>
 */
class ProfilesReportTest {

    @TempDir
    Path dir;

    /** The thesis's values, row by row (EXP02, EXP05, EXP03, EXP06), columns Salience, Sonar, both, non-attentive. */
    private static final double[] THESIS = {1692.66, 692.66, 365, 261.66, 590, 320, 242.3, 125.6, 271.66, 238, 226,
        261.66, 257, 222.6, 122.3, 125.6};

    /** good's counts in the same order (the non-attentive ones are EXP01's 40 and EXP04's 10). */
    private static final double[] GOOD = {140, 100, 60, 40, 90, 70, 50, 10, 50, 30, 20, 40, 80, 60, 4, 10};

    private static final Map<Configuration, Integer> GOOD_COUNT = new LinkedHashMap<>();
    private static final Configuration SAL = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
    private static final Configuration SON = new Configuration(Experiment.EXP02, StateMode.SONAR);
    private static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);

    static {
        int[][] rows = {{140, 100, 60}, {90, 70, 50}, {50, 30, 20}, {80, 60, 4}};
        Experiment[] ids = {Experiment.EXP02, Experiment.EXP05, Experiment.EXP03, Experiment.EXP06};
        StateMode[] modes = {StateMode.SALIENCE, StateMode.SONAR, StateMode.SALIENCE_SONAR};
        for (int r = 0; r < 4; r++) {
            for (int m = 0; m < 3; m++) {
                GOOD_COUNT.put(new Configuration(ids[r], modes[m]), rows[r][m]);
            }
        }
        GOOD_COUNT.put(EXP01, 40);
        GOOD_COUNT.put(new Configuration(Experiment.EXP04, StateMode.SONAR), 10);
    }

    /** Test run k of a run: forward 100, the counted action(s) {@code measure}, do nothing 2. */
    private static int[] counts(Configuration c, int measure) {
        return c.experiment().attentive() ? new int[] {100, measure, 2}
                : new int[] {100, measure - measure / 4, measure / 4, 2};
    }

    private static StoredRun stored(String root, RunResult r) {
        return new StoredRun(Path.of(root, r.slug(), "seed-" + r.seed()), r);
    }

    private static RunSet good() {
        List<StoredRun> runs = new ArrayList<>();
        for (Configuration c : Configuration.all()) {
            for (long seed = 1; seed <= 3; seed++) {
                int[][] test;
                if (c.equals(SAL)) {
                    // seeds' test runs (102, 118), (130, 150), (160, 180): means 110, 140, 170
                    int[][] byseed = {{102, 118}, {130, 150}, {160, 180}};
                    test = new int[][] {counts(c, byseed[(int) seed - 1][0]), counts(c, byseed[(int) seed - 1][1])};
                } else if (c.equals(EXP01)) {
                    // 40 turns in 3000 actions: a full-length run (test run 1 is marked collided by SyntheticRuns)
                    test = new int[][] {{2958, 30, 10, 2}, {2958, 30, 10, 2}};
                } else {
                    int m = GOOD_COUNT.get(c);
                    test = new int[][] {counts(c, m), counts(c, m)};
                }
                runs.add(stored("good", SyntheticRuns.run(c, seed, 20, test)));
            }
        }
        return new RunSet("good", Optional.empty(), List.of("good"), new ResultsScan(runs, List.of()));
    }

    private static RunSet spec() {
        List<StoredRun> runs = new ArrayList<>();
        for (Configuration c : Configuration.all()) {
            int m = c.equals(SON) ? 20 : 10;
            for (long seed = 1; seed <= 3; seed++) {
                runs.add(stored("results/spec", SyntheticRuns.run(c, seed, 20, new int[][] {counts(c, m),
                    counts(c, m)})));
            }
        }
        return new RunSet("spec", Optional.of(Profile.SPEC), List.of("results/spec"), new ResultsScan(runs,
                List.of()));
    }

    private static double rms(double[] ours) {
        double s = 0;
        for (int i = 0; i < THESIS.length; i++) {
            double l = Math.log((ours[i] + 1) / (THESIS[i] + 1));
            s += l * l;
        }
        return Math.sqrt(s / THESIS.length);
    }

    private static String f(String format, double v) {
        return String.format(Locale.ROOT, format, v);
    }

    private static String lineWith(String md, String start) {
        return md.lines().filter(l -> l.startsWith(start)).findFirst()
                .orElseThrow(() -> new AssertionError("no line starting with " + start + " in\n" + md));
    }

    @Test
    void theScoresAreTheHandWorkedOnes() {
        Scored g = ProfileComparison.score(good());
        Scored s = ProfileComparison.score(spec());
        // every row of good in the thesis's order: 6 pairs each
        assertEquals(24, g.verdict().pairsInOrder());
        assertEquals(24, g.verdict().pairsMeasured());
        assertEquals(16, g.verdict().cellsMeasured());
        // spec: EXP02 Sonar 20 above Salience 10 (out of order), above both and EXP01 (in order); ties out of order
        assertEquals(2, s.verdict().pairsInOrder());
        double[] specCounts = new double[16];
        java.util.Arrays.fill(specCounts, 10);
        specCounts[1] = 20;
        assertEquals(rms(GOOD), g.verdict().rms(), 1e-12);
        assertEquals(2.0327, g.verdict().rms(), 1e-4);
        assertEquals(rms(specCounts), s.verdict().rms(), 1e-12);
        assertEquals(3.2845, s.verdict().rms(), 1e-4);
        // C2: each of good's 6 salience runs (102..180) above all 6 of each other cell: U = 36, z = 2.80, p = 0.003
        assertEquals(Optional.of(true), g.verdict().c2());
        assertEquals(Optional.of(false), s.verdict().c2());
        // C3: reward 0.7 per action; good 0.7 · 242 ≥ 0.8 · 0.7 · 202; spec 0.7 · 112 ≥ 0.8 · 0.7 · 122
        assertEquals(Optional.of(true), g.verdict().c3());
        assertEquals(Optional.of(true), s.verdict().c3());
        assertEquals(List.of(g), ProfileComparison.closest(List.of(s, g)));

        // the cell EXP02 Salience: seeds 110, 140, 170; mean 140, sd 30, t(2) = 4.3027: ± 74.525
        ProfileComparison.Cell cell = g.cell(Experiment.EXP02, StateMode.SALIENCE.name());
        assertEquals(List.of(1L, 2L, 3L), cell.seeds());
        assertEquals(List.of(110.0, 140.0, 170.0), java.util.Arrays.stream(cell.perSeed()).boxed().toList());
        assertEquals(140, cell.mean(), 1e-12);
        assertEquals(65.4750, cell.ci().low(), 1e-4);
        assertEquals(214.5250, cell.ci().high(), 1e-4);

        // EXP01 in good: 6 test runs of 3000 actions, run 1 of each seed collided: 3 full, median 3000
        ProfileComparison.Survival e = g.survival(EXP01).orElseThrow();
        assertEquals(6, e.testRuns());
        assertEquals(3000, e.medianActions());
        assertEquals(3, e.fullLength());
        assertEquals(0.5, e.collisionRate());
        assertEquals(2100, e.reward().value(), 1e-9);
    }

    @Test
    void theSummaryShowsTheVerdictTheIntervalsAndEverySeed() {
        List<Scored> scored = List.of(ProfileComparison.score(spec()), ProfileComparison.score(good()));
        String md = SummaryMarkdown.render(scored, "scripts/conaim reproduce --profiles spec,good", Map.of("spec",
                "reproduction-spec.md", "good", "reproduction-good.md"), Map.of());
        List<String> lines = md.lines().toList();
        assertEquals("**The thesis's table is reproduced** under good (a profile reproduces it when claims C2 and C3"
                + " hold and at least 18 of the 24 pairs are in the thesis's order). ", lines.get(2),
                "without task scores the headline has no task sentence");
        assertEquals("# Reproduction of the thesis's learning experiments (§7.5): profiles spec, good", lines.get(0));
        assertEquals("**Verdict:** closest to the thesis: **good** — spec: 2 of 24 pairs in the thesis's order, RMS "
                + f("%.2f", rms(new double[] {10, 20, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10}))
                + " over 16 cells, C2 does not hold, C3 holds; good: 24 of 24 pairs in the thesis's order, RMS 2.03 over"
                + " 16 cells, C2 holds, C3 holds.", lines.get(4));
        assertTrue(lines.get(4).contains("RMS 3.28 over"), lines.get(4));
        assertEquals("Generated by `scripts/conaim reproduce --profiles spec,good` from the runs listed below. Do not"
                + " edit by hand: run the command again.", lines.get(6));
        assertEquals("- **spec** — `results/spec`: 42 complete runs of 14 of the 14 configurations; seeds 1–3;"
                + " 20 training episodes; 2 test runs of at most 3000 actions; parameters: the spec profile's. Details,"
                + " plots and every run: [reproduction-spec.md](reproduction-spec.md).", lineWith(md, "- **spec**"));
        assertTrue(lineWith(md, "- **good**").contains("parameters: no profile's"), md);
        assertEquals("| spec | 2 | 24 | 16 | 3.285 | does not hold | holds |", lineWith(md, "| spec |"));
        assertEquals("| good | 24 | 24 | 16 | 2.033 | holds | holds |", lineWith(md, "| good |"));
        // side by side: thesis, then each profile's mean [95% bootstrap interval, inside the seeds' range] and its
        // seeds (a t interval would be [65.48, 214.52], and reach below 0 for counts with a wider spread)
        assertEquals("| EXP02 | Salience | 1692.66 | 10.00 [10.00, 10.00] | 10.00, 10.00, 10.00 "
                + "| 140.00 [110.00, 170.00] | 110.00, 140.00, 170.00 |", lineWith(md, "| EXP02 | Salience |"));
        assertEquals("| EXP03 | non-attentive (EXP01) | 261.66 | 10.00 [10.00, 10.00] | 10.00, 10.00, 10.00 "
                + "| 40.00 [40.00, 40.00] | 40.00, 40.00, 40.00 |", lineWith(md, "| EXP03 | non-attentive"));
        // survival: spec's EXP01 runs last 112 actions (0.7 reward each: 78.4); good's 3000, half of them full
        // the collided share with its Wilson interval: 3 of 6
        assertEquals("| EXP01-sonar | 112 (0 of 6) | 0.50 [0.19, 0.81] | 78.40 [78.40, 78.40] | 3000 (3 of 6) | 0.50"
                + " [0.19, 0.81] | 2100.00 [2100.00, 2100.00] |", lineWith(md, "| EXP01-sonar |"));
        assertEquals(14, md.lines().filter(l -> l.matches("\\| EXP0\\d-[a-z-]+ \\|.*")).count());
    }

    @Test
    void oneSetReportsItsOwnVerdict() {
        Scored g = ProfileComparison.score(good());
        assertEquals("**Verdict:** **good**: 24 of 24 pairs in the thesis's order, RMS 2.03 over 16 cells, C2 holds,"
                + " C3 holds.", SummaryMarkdown.verdict(List.of(g)));
        // a set with only EXP01: 2 cells, no pair, no claim
        List<StoredRun> only = g.set().scan().runs().stream()
                .filter(r -> r.result().configuration().equals(EXP01)).toList();
        Scored e = ProfileComparison.score(new RunSet("calibrated", Optional.of(Profile.CALIBRATED), List.of("x"),
                new ResultsScan(only, List.of())));
        String mismatch = Profile.CALIBRATED.differences(only.get(0).result().config(), EXP01).isEmpty() ? ""
                : " (runs not made with the profile's parameters)";
        assertEquals("**Verdict:** **calibrated**" + mismatch + ": 0 of 24 pairs in the thesis's order (0 measurable),"
                + " RMS " + f("%.2f", Math.abs(Math.log(41 / 262.66))) + " over 2 of 16 cells, C2 not scored,"
                + " C3 not scored.", SummaryMarkdown.verdict(List.of(e)));
    }

    @Test
    void severalSetsGiveASummaryAndADetailedReportEach() throws IOException {
        Path md = dir.resolve("docs").resolve("reproduction.md");
        Files.createDirectories(md.resolveSibling("reproduction"));
        Path stale = md.resolveSibling("reproduction").resolve("EXP01-sonar-reward.png");
        Files.writeString(stale, "an earlier one-profile report's plot");
        ProfilesReport.Written w = ProfilesReport.write(List.of(spec(), good()), "scripts/conaim reproduce", md,
                (run, png) -> { });
        assertEquals(2, w.details().size());
        assertEquals(md.resolveSibling("reproduction-spec.md"), w.details().get(0).markdown());
        assertEquals(md.resolveSibling("reproduction-good"), w.details().get(1).plotDir());
        String summary = Files.readString(md);
        assertTrue(summary.contains("[reproduction-good.md](reproduction-good.md)"), summary);
        String detail = Files.readString(md.resolveSibling("reproduction-good.md"));
        assertTrue(detail.startsWith("# Reproduction of the thesis's learning experiments (§7.5): good\n\n**The thesis's"
                + " table is reproduced** under good"), detail);
        assertTrue(detail.contains("\n\n**Verdict:** **good**: 24 of 24"), detail);
        assertTrue(detail.contains("Part of [reproduction.md](reproduction.md), which compares the profiles spec, good"),
                detail);
        assertTrue(detail.contains("![EXP02-salience training reward](reproduction-good/EXP02-salience-reward.png)"));
        assertTrue(Files.isRegularFile(md.resolveSibling("reproduction-good").resolve("EXP02-salience-reward.png")));
        assertFalse(Files.exists(stale), "the summary draws no plot: the one-profile report's are removed");

        // one set: one report, the summary's sections first, then the detailed ones, plots beside it
        Path one = dir.resolve("one.md");
        ProfilesReport.write(List.of(good()), "scripts/conaim report good", one, (run, png) -> { });
        String text = Files.readString(one);
        assertTrue(text.startsWith("# Reproduction of the thesis's learning experiments (§7.5)\n\n**The thesis's table is"
                + " reproduced** under good"), text);
        assertTrue(text.contains("\n\n**Verdict:** **good**:"), text);
        assertTrue(text.contains("\nGenerated by `scripts/conaim report good` from `good`."), text);
        assertTrue(text.indexOf("## The thesis's table, side by side") < text.indexOf("## Test action counts against"),
                text);
        assertTrue(Files.isRegularFile(dir.resolve("one").resolve("EXP02-salience-reward.png")));
        assertFalse(Files.exists(dir.resolve("one-good.md")));
    }

    @Test
    void aFolderIsRecognisedByItsNameElseByItsRunsParameters() throws IOException {
        RunResult spec = SyntheticRuns.run(EXP01, 1, 3, new int[][] {counts(EXP01, 8)});
        Path plain = dir.resolve("node1");
        ResultsStore.write(plain, spec);
        assertEquals(Optional.of(Profile.SPEC), ProfileComparison.recognise(plain,
                ResultsStore.scan(List.of(plain))), "a run with the SPEC's parameters, at any scale");
        Path named = dir.resolve("calibrated");
        ResultsStore.write(named, spec);
        assertEquals(Optional.of(Profile.CALIBRATED), ProfileComparison.recognise(named,
                ResultsStore.scan(List.of(named))), "the folder's name wins");
        Path other = dir.resolve("other");
        var p = spec.config().toBuilder().alpha(0.25).build();
        ResultsStore.write(other, new RunResult(EXP01, 1, p, spec.actionNames(), spec.train(), spec.test(),
                spec.testTrajectories(), spec.attention(), 1, 10));
        assertEquals(Optional.empty(), ProfileComparison.recognise(other, ResultsStore.scan(List.of(other))));
        assertEquals(List.of("alpha: 0.25 vs 0.5"), Profile.SPEC.differences(p, EXP01));
    }
}
