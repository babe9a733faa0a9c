package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.SyntheticRuns;
import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.learning.StateMode;
import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PlotsTest {

    private static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
    private static final Configuration EXP02 = new Configuration(Experiment.EXP02, StateMode.SALIENCE);

    @TempDir
    Path dir;

    /** Decodes a PNG, checks that it is not nearly empty and that its SVG is beside it, as large. */
    static BufferedImage decode(Path png) throws IOException {
        assertTrue(Files.size(png) > 8_000, png + " is only " + Files.size(png) + " bytes");
        BufferedImage img = ImageIO.read(png.toFile());
        assertNotNull(img, png + " is not a readable PNG");
        assertSvgBeside(png, img.getWidth(), img.getHeight());
        return img;
    }

    /** Checks that {@code png}'s SVG exists, is an SVG document of the same size and draws something. */
    static void assertSvgBeside(Path png, int width, int height) throws IOException {
        Path svg = Figures.svgOf(png);
        assertTrue(Files.isRegularFile(svg), "no SVG beside " + png);
        String text = Files.readString(svg);
        assertTrue(text.startsWith("<?xml") && text.contains("<svg"), svg + " is not an SVG");
        assertTrue(text.contains("width=\"" + width + "px\"") && text.contains("height=\"" + height + "px\""),
                svg + " is not " + width + "×" + height);
        assertTrue(text.contains("<path"), svg + " draws nothing");
        assertTrue(text.trim().endsWith("</svg>"), svg + " is cut short");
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
    void curvesAreDecodablePngsAndSvgsWithALinePerPanel() throws IOException {
        Path reward = dir.resolve("reward.png");
        Plots.rewardCurve("EXP01 reward", seeds(EXP01), 10, reward);
        BufferedImage r = decode(reward);
        assertTrue(pixels(r, Plots.PALETTE[0]) > 200, "the reward line");

        Path actions = dir.resolve("actions.png");
        Plots.actionCurves("EXP01 actions", seeds(EXP01), 10, actions);
        BufferedImage a = decode(actions);
        for (int i = 0; i < 4; i++) {
            assertTrue(pixels(a, Plots.PALETTE[i]) > 20, "the panel of action " + i);
        }
        assertEquals(0, pixels(a, Plots.PALETTE[4]), "four actions, four colours");
        assertTrue(a.getHeight() > r.getHeight(), "four panels in two rows");

        Map<String, List<RunResult>> groups = new LinkedHashMap<>();
        groups.put("Salience", seeds(EXP02));
        groups.put("non-attentive", seeds(EXP01));
        Path cmp = dir.resolve("cmp.png");
        Plots.rewardComparison("EXP02 modes", groups, 10, cmp);
        BufferedImage c = decode(cmp);
        assertTrue(pixels(c, Plots.PALETTE[0]) > 20 && pixels(c, Plots.PALETTE[1]) > 20);
        assertTrue(pixels(c, Plots.REFERENCE) > 20, "each panel shows the other's mean in grey");
        assertThrows(IllegalArgumentException.class, () -> Plots.rewardCurve("none", List.of(), 10, reward));
    }

    @Test
    void theSameCurvesGiveTheSameBytes() throws IOException {
        Path a = dir.resolve("a.png");
        Path b = dir.resolve("b.png");
        Plots.actionCurves("EXP01 actions", seeds(EXP01), 10, a);
        Plots.actionCurves("EXP01 actions", seeds(EXP01), 10, b);
        assertArrayEquals(Files.readAllBytes(a), Files.readAllBytes(b));
        assertArrayEquals(Files.readAllBytes(Figures.svgOf(a)), Files.readAllBytes(Figures.svgOf(b)));
    }

    @Test
    void roundRangesAndSteps() {
        assertArrayEquals(new double[] {0, 70}, Plots.niceRange(0, 62), 1e-12); // step 10
        assertArrayEquals(new double[] {50, 250}, Plots.niceRange(58, 231), 1e-12); // step 25
        assertArrayEquals(new double[] {-20, 30}, Plots.niceRange(-14, 27), 1e-12); // step 10
        assertEquals(2.5, Plots.niceStep(2.1), 1e-12);
        assertEquals(0.2, Plots.niceStep(0.176), 1e-12);
    }

    @Test
    void theSvgIsCompactedWithoutChangingTheDrawing() {
        String lines = "<g>\n  <line style=\"s\" x1=\"1.234\" x2=\"2\" y1=\"3\" y2=\"4\"/>\n"
                + "  <line style=\"s\" x1=\"2\" x2=\"5.06\" y1=\"4\" y2=\"6\"/>\n"
                + "  <line style=\"t\" x1=\"5.06\" x2=\"7\" y1=\"6\" y2=\"8\"/>\n"
                + "  <rect style=\"fill-opacity:0.2745\" x=\"-0.04\"/>\n<text x=\"3.14159\">1: 0.115</text></g>";
        // one polyline of two segments, then a line of another style; numbers to 0.1 px, opacity and text kept
        assertEquals("<g>\n  <path style=\"s\" d=\"M1.2,3 L2,4 L5.1,6\"/>\n  <path style=\"t\" d=\"M5.1,6 L7,8\"/>\n"
                + "  <rect style=\"fill-opacity:0.2745\" x=\"0\"/>\n<text x=\"3.1\">1: 0.115</text></g>",
                Figures.compact(lines));
        assertEquals("<clipPath id=\"clip1\"/><clipPath id=\"clip2\"/><g clip-path=\"url(#clip1)\"/>",
                Figures.stableIds("<clipPath id=\"clip-93\"/><clipPath id=\"clip77\"/><g clip-path=\"url(#clip-93)\"/>"));
    }

    @Test
    void theAttentionPlotIsARasterWithTheWinnerMarked() throws IOException {
        RunResult r = SyntheticRuns.run(EXP02, 1, 3, new int[][] {{1, 2, 3}}, 300);
        Path png = dir.resolve("attention.png");
        Plots.attention("salience", r.attention(), png);
        BufferedImage img = decode(png);
        int withWinner = pixels(img, Color.BLACK);

        // the same trace without winners: the winner's black bars are gone
        List<AttentionSample> none = r.attention().stream()
                .map(s -> new AttentionSample(s.tMs(), s.salience(), AttentionSample.NO_WINNER)).toList();
        Path png2 = dir.resolve("none.png");
        Plots.attention("salience", none, png2);
        int without = pixels(decode(png2), Color.BLACK);
        assertTrue(withWinner > without + 300, withWinner + " black pixels with winners, " + without + " without");

        // one direction always the most salient: its row is drawn in the scale's darkest colour
        List<AttentionSample> one = new ArrayList<>();
        for (int k = 0; k < 300; k++) {
            double[] m = new double[8];
            m[5] = 2.0;
            one.add(new AttentionSample(100L * k, m, -1));
        }
        Path dark = dir.resolve("dark.png");
        Plots.attention("one", one, dark);
        assertTrue(pixels(decode(dark), MapRaster.sequential(1)) > 500, "row 5 at the run's largest salience");

        // 300 s of samples: only the first 120 s are drawn, four strips of 30 s, as 120 s of samples
        Path longPng = dir.resolve("long.png");
        Path twoMin = dir.resolve("two-minutes.png");
        Plots.attention("long", trace(3000), longPng);
        Plots.attention("two minutes", trace(1200), twoMin);
        assertEquals(decode(twoMin).getHeight(), decode(longPng).getHeight());
        assertTrue(decode(longPng).getHeight() > decode(png).getHeight() + 300, "four strips, not one");

        Path zero = dir.resolve("zero.png");
        Plots.attention("flat", List.of(new AttentionSample(0, new double[8], -1),
                new AttentionSample(100, new double[8], -1)), zero);
        assertNotNull(ImageIO.read(zero.toFile()));
        assertThrows(IllegalArgumentException.class, () -> Plots.attention("empty", List.of(), zero));
    }

    private static List<AttentionSample> trace(int n) {
        List<AttentionSample> out = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            double[] m = new double[8];
            m[k % 8] = 1.0;
            out.add(new AttentionSample(100L * k, m, k % 8));
        }
        return out;
    }

    @Test
    void theTrajectoryRenderersDrawEachRunWithItsStartEndAndCollision() throws IOException {
        RunResult r = SyntheticRuns.run(EXP02, 1, 3, new int[][] {{1, 2, 3}, {1, 2, 3}});
        Path png = dir.resolve("traj.png");
        new XChartTrajectoryRenderer().render(r, png);
        BufferedImage img = decode(png);
        assertTrue(pixels(img, Plots.PALETTE[0]) > 50 && pixels(img, Plots.PALETTE[1]) > 50);
        assertEquals(0, pixels(img, Plots.PALETTE[2]), "two runs, two colours");
        assertTrue(Files.readString(Figures.svgOf(png)).contains("test run 1: 6 actions, collided"),
                "the legend names each run and whether it collided");

        Path scene = dir.resolve("scene.png");
        new SceneTrajectoryRenderer().render(r, scene);
        BufferedImage withScene = decode(scene);
        // the static scene's walls are dark grey, its green cylinder green
        assertTrue(pixels(withScene, Plots.PALETTE[0]) > 50);
        assertTrue(withScene.getHeight() > 400 && withScene.getWidth() > 400);

        RunResult empty = new RunResult(r.configuration(), 2, r.config(), r.actionNames(), r.train(),
                r.test().subList(0, 1), List.of(List.<TimedPose>of()), r.attention(), 1, 1);
        Path none = dir.resolve("empty.png");
        new XChartTrajectoryRenderer().render(empty, none);
        assertNotNull(ImageIO.read(none.toFile()));
        assertTrue(Files.exists(Figures.svgOf(none)));
    }
}
