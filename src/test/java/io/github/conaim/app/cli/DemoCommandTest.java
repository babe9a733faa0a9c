package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.experiment.run.GreedyDrive;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.Overlay;
import io.github.conaim.sim.WorldRenderer;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.Collectors;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DemoCommandTest {

    @TempDir
    Path dir;

    private static final Configuration EXP02 = new Configuration(Experiment.EXP02, StateMode.SALIENCE);

    @Test
    void withoutADisplayItSaysHowToRenderOffscreen() {
        // surefire runs with java.awt.headless=true; it fails before training anything
        CliRun r = CliRun.of("demo", "--episodes", "1000000");
        assertEquals(1, r.exit());
        assertEquals("conaim demo: error: no display (headless); use --frames N --png FILE to render offscreen",
                r.err().trim());
    }

    @Test
    void thePngShowsTheAgentTheCommandTrained() throws IOException {
        Path cfg = RunCommandTest.smallConfig(dir);
        Path png = dir.resolve("demo.png");
        CliRun r = CliRun.of("demo", "EXP02", "--episodes", "2", "--profile", "spec", "--config", cfg.toString(), "--seed",
                "4", "--frames", "40", "--png", png.toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        String[] lines = r.out().split("\n");
        assertTrue(lines[0].startsWith("demo: trained EXP02-salience seed 4 for 2 episodes in "), r.out());

        // the same training and 40 greedy cycles, drawn with the demo's overlay
        ExperimentConfig p = ExperimentConfig.load(cfg).toBuilder().episodes(2).testRuns(0).checkpointEvery(2).build();
        Scene scene = new SceneLoader().loadStandard("static");
        Path cp = dir.resolve("cp");
        new ExperimentRun(EXP02, p, scene, 4, cp).run();
        GreedyDrive d = GreedyDrive.fromCheckpoint(EXP02, p, scene, 4, cp);
        for (int i = 0; i < 40; i++) {
            d.cycle();
        }
        assertEquals(DemoCommand.summary(d), lines[1]);
        assertEquals("wrote " + png + " and " + dir.resolve("demo.svg"), lines[2]);
        assertTrue(Files.readString(dir.resolve("demo.svg")).contains("<svg"), "an SVG of the same frame");
        Overlay o = DemoCommand.overlay(d);
        assertArrayEquals(d.salience(), o.salience(), "the salience strip");
        assertEquals(8, o.salience().length);
        assertEquals(d.winner(), o.winner(), "the winner's arrow");
        assertEquals(d.trajectory(), o.trajectory());
        assertTrue(o.caption().startsWith("EXP02-salience greedy  episode "), o.caption());

        BufferedImage expected = new WorldRenderer(scene, 900).render(d.world(), o);
        BufferedImage actual = ImageIO.read(png.toFile());
        assertEquals(expected.getWidth(), actual.getWidth());
        assertEquals(expected.getHeight(), actual.getHeight());
        for (int y = 0; y < expected.getHeight(); y++) {
            for (int x = 0; x < expected.getWidth(); x++) {
                if ((expected.getRGB(x, y) & 0xffffff) != (actual.getRGB(x, y) & 0xffffff)) {
                    throw new AssertionError("pixel (" + x + ", " + y + ") differs");
                }
            }
        }
    }

    @Test
    void withStoredResultsItDrivesTheStoredTable() throws IOException {
        Path results = dir.resolve("results");
        CliRun run = CliRun.of("run", "EXP02", "--episodes", "3", "--test-runs", "1", "--out", results.toString(),
                "--no-progress", "--config", RunCommandTest.smallConfig(dir).toString());
        assertEquals(0, run.exit(), run.err());
        Path runDir = results.resolve("EXP02-focus").resolve("seed-1");
        RunResult stored = ResultsStore.read(runDir);
        EpisodeMetrics test0 = stored.test().get(0);

        // as many cycles as the stored test run 0 (one more, the final one, if it was truncated)
        CliRun r = CliRun.of("demo", "--results", results.toString(), "--frames", Integer.toString(test0.steps()),
                "--png", dir.resolve("d.png").toString());
        assertEquals(0, r.exit(), r.err());
        String[] lines = r.out().split("\n");
        assertEquals("demo: the table of " + runDir + " after episode 3 of 3 (complete run)", lines[0]);
        String counts = Arrays.stream(new String[] {"MOVE_FORWARD", "ROTATE_TOWARDS_WINNER", "DO_NOTHING"})
                .map(a -> a + "=" + test0.actionCount(stored.actionNames().indexOf(a)))
                .collect(Collectors.joining(" "));
        assertEquals("EXP02-focus: " + (test0.steps() + (test0.collided() ? 0 : 1)) + " cycles, episode 0, 1 ended ("
                + (test0.collided() ? 1 : 0) + " collisions); actions " + counts, lines[1]);
        assertEquals("wrote " + dir.resolve("d.png") + " and " + dir.resolve("d.svg"), lines[2]);
    }

    @Test
    void badArgumentsExitWith2AndSayWhy() throws IOException {
        Path empty = Files.createDirectories(dir.resolve("empty"));
        String png = dir.resolve("x.png").toString();
        String[][] cases = {
            {"conaim: --frames and --png go together: --frames N --png FILE", "--frames", "3"},
            {"conaim: --frames: must be in [1, 1000000], got 0", "--frames", "0", "--png", png},
            {"conaim: --frames: must be in [1, 1000000], got 2147483647", "--frames", "2147483647", "--png", png},
            {"conaim: --episodes must be positive, got 0", "--episodes", "0", "--frames", "1", "--png", png},
            {"conaim: --results drives with the stored run's table and parameters: drop --episodes, --profile and --config",
                "--results", empty.toString(), "--episodes", "5", "--frames", "1", "--png", png},
            {"conaim: --results " + dir.resolve("none") + ": no such directory", "--results",
                dir.resolve("none").toString(), "--frames", "1", "--png", png},
            {"conaim: " + empty.resolve("EXP02-focus").resolve("seed-1").resolve("checkpoint") + ": no trained table"
                + " there; make one with: scripts/conaim run EXP02 --mode focus --seed 1 --out " + empty,
                "--results", empty.toString(), "--frames", "1", "--png", png},
            {"conaim: EXP01 is not run with mode salience; its modes: sonar; the encoders beyond the thesis it can run: sonar-sectors, sonar-nearest", "EXP01", "--mode", "salience"},
            {"conaim: unknown mode 'x'; known: salience, sonar, salience-sonar (the thesis's), focus, focus-winner-clearance, focus-salience, sonar-sectors, sonar-nearest, salient-clearance (beyond the thesis)", "--mode", "x"},
        };
        for (String[] c : cases) {
            String[] args = new String[c.length];
            args[0] = "demo";
            System.arraycopy(c, 1, args, 1, c.length - 1);
            CliRun r = CliRun.of(args);
            assertEquals(2, r.exit(), String.join(" ", args) + ": " + r.err());
            assertEquals(c[0], r.err().trim(), String.join(" ", args));
        }
        assertTrue(Files.notExists(Path.of(png)));
    }
}
