package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredRun;
import io.github.conaim.experiment.results.SyntheticRuns;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReproductionReportTest {

    private static final Configuration SAL = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
    private static final Configuration SON = new Configuration(Experiment.EXP02, StateMode.SONAR);
    private static final Configuration SAL_SON = new Configuration(Experiment.EXP02, StateMode.SALIENCE_SONAR);
    private static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
    private static final Configuration EXP04 = new Configuration(Experiment.EXP04, StateMode.SONAR);

    @TempDir
    Path dir;

    /**
     * A run whose test runs count {@code measure[k]} of the thesis's action in run k: the rotate
     * action of an attentive agent, TURN_LEFT + TURN_RIGHT (split unevenly) for a non-attentive one.
     */
    private static RunResult run(Configuration c, long seed, int... measure) {
        int[][] counts = new int[measure.length][];
        for (int k = 0; k < measure.length; k++) {
            counts[k] = c.experiment().attentive() ? new int[] {100, measure[k], 2}
                    : new int[] {100, measure[k] - measure[k] / 3, measure[k] / 3, 2};
        }
        return SyntheticRuns.run(c, seed, 20, counts);
    }

    private static StoredRun stored(RunResult r) {
        return new StoredRun(Path.of("results", r.slug(), "seed-" + r.seed()), r);
    }

    /** The markdown of in-memory runs, without plots. */
    private static String markdown(RunResult... runs) {
        List<StoredRun> stored = new ArrayList<>();
        for (RunResult r : runs) {
            stored.add(stored(r));
        }
        ReportMarkdown.PlotLinks none = new ReportMarkdown.PlotLinks() {
            @Override
            public Optional<String> link(String name) {
                return Optional.empty();
            }

            @Override
            public Optional<String> failure(String name) {
                return Optional.empty();
            }
        };
        return new ReportMarkdown(new ResultsScan(stored, List.of()), List.of("results"), none).render();
    }

    private static String lineWith(String md, String start) {
        return md.lines().filter(l -> l.startsWith(start)).findFirst()
                .orElseThrow(() -> new AssertionError("no line starting with " + start + " in\n" + md));
    }

    @Test
    void twoSeedsGiveTheMeanAndSampleStdBesideTheThesisValue() {
        // seed 1: mean of (50, 40, 60) = 50; seed 2: 70. Across seeds: 60 ± sqrt(((−10)² + 10²) / 1) = 14.142
        String md = markdown(run(SAL, 1, 50, 40, 60), run(SAL, 2, 70, 70, 70));
        String grid = lineWith(md, "| EXP02 rotate towards winner |");
        assertEquals("| EXP02 rotate towards winner | 60.00 ± 14.14 / 1692.66 | not run / 692.66 | not run / 365 "
                + "| not run / 261.66 |", grid);
        // 60 / 1692.66 = 0.03545
        assertTrue(md.contains("| EXP02 | Salience | EXP02-salience | ROTATE_TOWARDS_WINNER | 2 | 60.00 ± 14.14 "
                + "| 1692.66 | 0.035 |"), md);
        assertTrue(md.contains("| EXP05 | Salience + Sonar | EXP05-salience-sonar | ROTATE_TOWARDS_WINNER | 0 "
                + "| not run | 242.3 | n/a |"), md);
        assertTrue(md.contains("### EXP02 (static scene, go-to-salience agent)"), md);
        assertFalse(md.contains("### EXP01 ("), "no EXP01 runs, no test table of EXP01");
        // every action of the test phase, across seeds: forward 100 in every run, do nothing 2
        assertTrue(md.contains("| Salience | 2 | 100.00 ± 0.00 | 60.00 ± 14.14 | 2.00 ± 0.00 |"), md);
    }

    @Test
    void theNonAttentiveColumnSumsBothTurns() {
        // turns of 30 = 20 left + 10 right; of 45 = 30 + 15: mean 37.5, sd sqrt(2 · 7.5²) = 10.61
        String md = markdown(run(EXP01, 1, 30), run(EXP01, 2, 45));
        String grid = lineWith(md, "| EXP03 rotate away from winner |");
        assertTrue(grid.endsWith("| 37.50 ± 10.61 / 261.66 |"), grid);
        assertTrue(md.contains("| EXP02 | non-attentive | EXP01-sonar | TURN_LEFT+TURN_RIGHT | 2 | 37.50 ± 10.61 "
                + "| 261.66 | 0.143 |"), md);
        assertTrue(md.contains("TURN_LEFT + TURN_RIGHT"), "the resolution is stated");
    }

    @Test
    void agreementStatementsFollowTheNumbers() {
        // ours in the thesis's order: Salience 60 > Sonar 40 > Salience + Sonar 30 > non-attentive 20
        String agree = markdown(run(SAL, 1, 60), run(SON, 1, 40), run(SAL_SON, 1, 30), run(EXP01, 1, 20));
        String order = lineWith(agree, "- **EXP02** (rotate towards winner)");
        assertTrue(order.contains("the thesis's order Salience > Sonar > Salience + Sonar > non-attentive **holds**"),
                order);
        assertTrue(order.contains("(6 of 6 pairs in the thesis's order)"), order);
        String most = lineWith(agree, "- **EXP02**: in the thesis yes");
        assertTrue(most.contains("ours **yes** (Salience 60.00, next Sonar 40.00): agrees."), most);
        assertTrue(lineWith(agree, "- **EXP05** (rotate towards winner)").contains("cannot be checked: no column"));
        // EXP03's row has only the non-attentive column
        assertTrue(lineWith(agree, "- **EXP03** (rotate away from winner)")
                .contains("cannot be checked: only non-attentive has runs"));

        // Salience drops below every other column: its three pairs leave the thesis's order
        String flipped = markdown(run(SAL, 1, 10), run(SON, 1, 40), run(SAL_SON, 1, 30), run(EXP01, 1, 20));
        order = lineWith(flipped, "- **EXP02** (rotate towards winner)");
        assertTrue(order.contains("**does not hold** in ours, Sonar (40.00) > Salience + Sonar (30.00) > "
                + "non-attentive (20.00) > Salience (10.00) (3 of 6 pairs in the thesis's order; out of order: "
                + "Salience 10.00 vs Sonar 40.00, Salience 10.00 vs Salience + Sonar 30.00, Salience 10.00 vs "
                + "non-attentive 20.00)"), order);
        most = lineWith(flipped, "- **EXP02**: in the thesis yes");
        assertTrue(most.contains("ours **no** (Salience 10.00, next Sonar 40.00): differs."), most);

        // with a column missing, the comparison says so
        String partial = markdown(run(SAL, 1, 60), run(SON, 1, 40));
        order = lineWith(partial, "- **EXP02** (rotate towards winner)");
        assertTrue(order.contains("(1 of 1 pairs in the thesis's order); compared without Salience + Sonar, "
                + "non-attentive, which have no runs."), order);
    }

    @Test
    void theStaticAgainstDynamicStatementFollowsTheNumbers() {
        // the thesis: 7 of its 7 pairs have fewer counted actions in the dynamic scene (125.6 < 261.66,
        // 590 < 1692.66, 320 < 692.66, 242.3 < 365, 257 < 271.66, 222.6 < 238, 122.3 < 226)
        String fewer = markdown(run(EXP01, 1, 20), run(EXP04, 1, 10));
        String line = lineWith(fewer, "- Fewer counted actions");
        assertTrue(line.contains("the thesis in 7 of 7 pairs of configurations; ours in 1 of the 1 pairs with runs "
                + "in both scenes."), line);
        String more = markdown(run(EXP01, 1, 20), run(EXP04, 1, 30));
        line = lineWith(more, "- Fewer counted actions");
        assertTrue(line.contains("ours in 0 of the 1 pairs with runs in both scenes (not fewer: EXP04-sonar 30.00 vs "
                + "EXP01-sonar 20.00)."), line);
    }

    @Test
    void salienceAgainstSonarComparesTheDifferenceWithTheSpread() {
        // test reward = 0.7 · steps; steps = 100 + m + 2. Salience seeds m = 60, 62; Sonar 40, 42
        String md = markdown(run(SAL, 1, 60), run(SAL, 2, 62), run(SON, 1, 40), run(SON, 2, 42));
        String line = lineWith(md, "- **EXP02**: test mean reward over the salience map");
        // means 0.7 · 163 = 114.10 and 0.7 · 143 = 100.10, sds 0.7 · sqrt(2) = 0.99: the difference 14 is larger
        assertTrue(line.contains("114.10 ± 0.99 against 100.10 ± 0.99 over the sonars (ratio 1.140); the difference, "
                + "14.00, is **larger than** the larger across-seed std (0.99)."), line);
        String close = markdown(run(SAL, 1, 40), run(SAL, 2, 70), run(SON, 1, 40), run(SON, 2, 42));
        line = lineWith(close, "- **EXP02**: test mean reward over the salience map");
        assertTrue(line.contains("is **within** the larger across-seed std"), line);
    }

    @Test
    void writesTheReportWithLinkedPlotsAndListsMissingRuns() throws IOException {
        Path results = dir.resolve("results");
        ResultsStore.write(results, run(SAL, 1, 50, 40, 60));
        ResultsStore.write(results, run(SAL, 2, 70, 70, 70));
        ResultsStore.write(results, run(EXP01, 1, 20));
        Path unfinished = results.resolve("EXP02-sonar").resolve("seed-3");
        Files.createDirectories(unfinished);
        Files.writeString(unfinished.resolve("train.csv"), "phase");
        Path md = dir.resolve("docs").resolve("reproduction.md");
        Path plots = ReproductionReport.plotDir(md);
        assertEquals(dir.resolve("docs").resolve("reproduction"), plots);
        AtomicFiles.writeString(plots.resolve("EXP06-sonar-reward.png"), "stale");
        AtomicFiles.writeString(plots.resolve("EXP06-sonar-reward.svg"), "stale");
        AtomicFiles.writeString(plots.resolve("notes.txt"), "kept");

        ReproductionReport.Written w = ReproductionReport.write(List.of(results), md, new XChartTrajectoryRenderer());
        assertEquals(3, w.runs());
        assertEquals(2, w.configurations());
        assertEquals(1, w.incomplete());
        String text = Files.readString(md);
        assertTrue(text.contains("| EXP02-sonar | 3 | `" + unfinished + "` | no summary.json (the run did not "
                + "finish); files: train.csv |"), text);
        assertTrue(text.contains("Configurations without a complete run: `EXP02-sonar`, `EXP02-salience-sonar`, "
                + "`EXP03-salience`"), text);

        // every link resolves from the markdown's folder to a decodable PNG
        Matcher m = Pattern.compile("!\\[[^]]*]\\(([^)]+)\\)").matcher(text);
        List<String> links = new ArrayList<>();
        while (m.find()) {
            links.add(m.group(1));
        }
        assertTrue(links.contains("reproduction/EXP02-salience-reward.png"), links.toString());
        assertTrue(links.contains("reproduction/EXP02-salience-attention.png"), links.toString());
        assertTrue(links.contains("reproduction/EXP01-sonar-trajectories.png"), links.toString());
        assertTrue(links.contains("reproduction/EXP02-reward-modes.png"), links.toString());
        assertFalse(links.contains("reproduction/EXP01-sonar-attention.png"), "non-attentive: no attention plot");
        assertEquals(w.plots().size(), links.size());
        for (String link : links) {
            Path png = md.getParent().resolve(link);
            assertNotNull(ImageIO.read(png.toFile()), link);
            assertTrue(Files.isRegularFile(Figures.svgOf(png)), "every plot has its SVG: " + link);
            assertTrue(text.contains("](" + link + ")](" + link.replace(".png", ".svg") + ")"), "and links it");
        }
        assertFalse(Files.exists(plots.resolve("EXP06-sonar-reward.png")), "a stale plot is removed");
        assertFalse(Files.exists(plots.resolve("EXP06-sonar-reward.svg")), "with its SVG");
        assertTrue(Files.exists(plots.resolve("notes.txt")), "other files are left alone");
        try (var s = Files.list(md.getParent())) {
            assertTrue(s.noneMatch(p -> p.getFileName().toString().endsWith(".tmp")));
        }

        assertTrue(text.contains("| EXP01-sonar | 1 | 20 | 1 | — | 13.5 | 20007 | 1482 | `"), text);

        // the same runs give the same report
        ReproductionReport.write(List.of(results), md, new XChartTrajectoryRenderer());
        assertEquals(text, Files.readString(md));

        // a Piagetian report beside it gets a section that links it; without one there is none
        assertFalse(text.contains("## Beyond the thesis"), "no Piagetian report yet");
        Files.writeString(md.resolveSibling("reproduction-piaget.md"), "# Piagetian\n");
        ReproductionReport.write(List.of(results), md, new XChartTrajectoryRenderer());
        String withPiaget = Files.readString(md);
        assertTrue(withPiaget.startsWith(text), "the section is appended");
        assertTrue(withPiaget.contains("## Beyond the thesis: Piagetian experiments"), withPiaget);
        assertTrue(withPiaget.contains("[reproduction-piaget.md](reproduction-piaget.md)"), withPiaget);
    }

    @Test
    void aResumedRunsCyclesPerSecondIsLeftOutOfTheTotal() {
        RunResult straight = run(EXP01, 1, 20); // SyntheticRuns: 20 episodes → 20 007 cycles in 13.5 s
        RunResult r = run(EXP01, 2, 20);
        RunResult resumed = new RunResult(r.configuration(), 2, r.config(), r.actionNames(), r.train(), r.test(),
                r.testTrajectories(), r.attention(), 2.0, 20_007, 15);
        String md = markdown(straight, resumed);
        assertTrue(md.contains("| EXP01-sonar | 2 | 20 | 1 | episode 15 | 2.0 | 20007 | 10004 (resumed) |"), md);
        // 20 007 / 13.5 = 1482.0, from the straight run only
        assertTrue(md.contains("| **total** | | | | | 15.5 | 40014 | 1482 (runs not resumed) | |"), md);
    }

    @Test
    void theTrajectoryRendererHookGetsTheSceneAndTheFirstSeedsRuns() throws IOException {
        Path results = dir.resolve("results");
        RunResult seed1 = run(SAL, 1, 5, 6);
        ResultsStore.write(results, run(SAL, 4, 9, 9, 9));
        ResultsStore.write(results, seed1);
        ResultsStore.write(results, run(EXP04, 1, 3));
        List<String> calls = new ArrayList<>();
        List<List<List<TimedPose>>> given = new ArrayList<>();
        TrajectoryRenderer recording = (run, png) -> {
            String scene = run.configuration().experiment().scene();
            calls.add(scene + ":" + run.seed() + ":" + run.testTrajectories().size() + ":" + png.getFileName());
            given.add(run.testTrajectories());
            if (scene.equals("dynamic")) {
                throw new IllegalStateException("no dynamic scene here");
            }
            new XChartTrajectoryRenderer().render(run, png);
        };
        Path md = dir.resolve("report.md");
        ReproductionReport.Written w = ReproductionReport.write(List.of(results), md, recording);
        assertEquals(List.of("static:1:2:EXP02-salience-trajectories.png", "dynamic:1:1:EXP04-sonar-trajectories.png"),
                calls);
        assertEquals(seed1.testTrajectories(), given.get(0));
        assertEquals("no dynamic scene here", w.failedPlots().get("EXP04-sonar-trajectories.png"));
        String text = Files.readString(md);
        assertTrue(text.contains("*EXP04-sonar test trajectories: the plot could not be drawn: no dynamic scene here*"),
                text);
        assertTrue(text.contains("[![EXP02-salience test trajectories](report/EXP02-salience-trajectories.png)]"
                + "(report/EXP02-salience-trajectories.svg)"), "the image links its SVG: " + text);
        assertTrue(Files.isRegularFile(dir.resolve("report/EXP02-salience-trajectories.svg")));
    }
}
