package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.AttentionSample;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentId;
import io.github.conaim.experiment.RunResult;
import io.github.conaim.experiment.TimedPose;
import io.github.conaim.learning.StateMode;
import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PlotsTest {

    private static final Configuration EXP01 = new Configuration(ExperimentId.EXP01, StateMode.SONAR);
    private static final Configuration EXP02 = new Configuration(ExperimentId.EXP02, StateMode.SALIENCE);

    @TempDir
    Path dir;

    /** Decodes a PNG and checks its size and that it is not nearly empty. */
    static BufferedImage decode(Path png, int width, int height) throws IOException {
        assertTrue(Files.size(png) > 8_000, png + " is only " + Files.size(png) + " bytes");
        BufferedImage img = ImageIO.read(png.toFile());
        assertNotNull(img, png + " is not a readable PNG");
        assertEquals(width, img.getWidth());
        assertEquals(height, img.getHeight());
        return img;
    }

    /** @return pixels of exactly {@code c} */
    static int pixels(BufferedImage img, Color c) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if ((img.getRGB(x, y) & 0xffffff) == (c.getRGB() & 0xffffff)) {
                    n++;
                }
            }
        }
        return n;
    }

    private static List<RunResult> seeds(Configuration c) {
        int[][] test = {new int[c.experiment().actions().size()]};
        return List.of(SyntheticRuns.run(c, 1, 60, test), SyntheticRuns.run(c, 2, 50, test));
    }

    @Test
    void curvesAreDecodablePngsWithALinePerSeries() throws IOException {
        Path reward = dir.resolve("reward.png");
        Plots.rewardCurve("EXP01 reward", seeds(EXP01), 10, reward);
        BufferedImage r = decode(reward, Plots.WIDTH, Plots.HEIGHT);
        assertTrue(pixels(r, Plots.PALETTE[0]) > 200, "the reward line");

        Path actions = dir.resolve("actions.png");
        Plots.actionCurves("EXP01 actions", seeds(EXP01), 10, actions);
        BufferedImage a = decode(actions, Plots.WIDTH, Plots.HEIGHT);
        for (int i = 0; i < 4; i++) {
            assertTrue(pixels(a, Plots.PALETTE[i]) > 20, "the line of action " + i);
        }
        assertEquals(0, pixels(a, Plots.PALETTE[4]), "four actions, four colours");

        Map<String, List<RunResult>> groups = new LinkedHashMap<>();
        groups.put("Salience", seeds(EXP02));
        groups.put("non-attentive", seeds(EXP01));
        Path cmp = dir.resolve("cmp.png");
        Plots.rewardComparison("EXP02 modes", groups, 10, cmp);
        BufferedImage c = decode(cmp, Plots.WIDTH, Plots.HEIGHT);
        assertTrue(pixels(c, Plots.PALETTE[0]) > 20 && pixels(c, Plots.PALETTE[1]) > 20);
        assertThrows(IllegalArgumentException.class, () -> Plots.rewardCurve("none", List.of(), 10, reward));
    }

    @Test
    void theAttentionPlotDrawsTheWinner() throws IOException {
        RunResult r = SyntheticRuns.run(EXP02, 1, 3, new int[][] {{1, 2, 3}}, 300);
        Path png = dir.resolve("attention.png");
        Plots.attention("salience", r.attention(), png);
        BufferedImage img = decode(png, Plots.WIDTH, 560);
        int withWinner = pixels(img, Color.BLACK);

        // the same trace without winners: the winner's black step line is gone
        List<AttentionSample> none = r.attention().stream()
                .map(s -> new AttentionSample(s.tMs(), s.salience(), AttentionSample.NO_WINNER)).toList();
        Path png2 = dir.resolve("none.png");
        Plots.attention("salience", none, png2);
        int without = pixels(decode(png2, Plots.WIDTH, 560), Color.BLACK);
        assertTrue(withWinner > without + 300, withWinner + " black pixels with winners, " + without + " without");

        Path zero = dir.resolve("zero.png");
        Plots.attention("flat", List.of(new AttentionSample(0, new double[8], -1),
                new AttentionSample(100, new double[8], -1)), zero);
        assertNotNull(ImageIO.read(zero.toFile()));
        assertThrows(IllegalArgumentException.class, () -> Plots.attention("empty", List.of(), zero));
    }

    @Test
    void theFallbackTrajectoryRendererDrawsEachRun() throws IOException {
        RunResult r = SyntheticRuns.run(EXP02, 1, 3, new int[][] {{1, 2, 3}, {1, 2, 3}});
        Path png = dir.resolve("traj.png");
        new XChartTrajectoryRenderer().render("static", r.testTrajectories(), png);
        BufferedImage img = decode(png, XChartTrajectoryRenderer.SIZE, XChartTrajectoryRenderer.SIZE + 10);
        assertTrue(pixels(img, Plots.PALETTE[0]) > 50 && pixels(img, Plots.PALETTE[1]) > 50);
        assertEquals(0, pixels(img, Plots.PALETTE[2]), "two runs, two colours");

        Path empty = dir.resolve("empty.png");
        new XChartTrajectoryRenderer().render("static", List.of(List.<TimedPose>of()), empty);
        assertNotNull(ImageIO.read(empty.toFile()));
    }
}
