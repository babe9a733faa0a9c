package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.stats.Statistics;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class EffectPlotTest {

    /** A study's shape: ten factors, four configurations, some factors not read, one effect undefined. */
    static final List<EffectPlot.Factor> FACTORS = List.of(
            new EffectPlot.Factor("learner", "STANDARD", "CST"),
            new EffectPlot.Factor("turns", "spec", "inplace4"),
            new EffectPlot.Factor("rotateLimit", "2", "7.07"),
            new EffectPlot.Factor("latch", "ON_SELECTION", "EVERY_CYCLE"),
            new EffectPlot.Factor("collision", "0", "-10"),
            new EffectPlot.Factor("cycle", "100", "200"),
            new EffectPlot.Factor("salienceScaling", "MIN_MAX", "ABSOLUTE"),
            new EffectPlot.Factor("eMeaning", "1-eps", "eps"),
            new EffectPlot.Factor("testEpsilon", "0", "0.05"),
            new EffectPlot.Factor("testTable", "frozen", "learning"));
    static final List<String> PANELS = List.of("EXP01-sonar", "EXP02-salience", "EXP02-sonar", "EXP02-salience-sonar");

    static List<List<EffectPlot.Cell>> cells() {
        List<List<EffectPlot.Cell>> out = new ArrayList<>();
        for (int p = 0; p < PANELS.size(); p++) {
            List<EffectPlot.Cell> row = new ArrayList<>();
            for (int f = 0; f < FACTORS.size(); f++) {
                boolean notRead = (p == 0 && (f == 2 || f == 3 || f == 6)) || (p == 1 && f == 1);
                if (notRead) {
                    row.add(new EffectPlot.NotRead());
                } else if (p == 3 && f == 9) {
                    row.add(new EffectPlot.Undefined());
                } else {
                    double v = (f % 3 - 1) * 120.0 * (p + 1) / 2 + 15 * f;
                    double h = 40 + 10 * f;
                    row.add(new EffectPlot.Effect(new Statistics.Estimate(v, v - h, v + h, 32)));
                }
            }
            out.add(row);
        }
        return out;
    }

    @Test
    void rowsAreSortedByTheLargestEffectAndUndefinedOrUnreadOnesDoNotCountAsZero() {
        List<Integer> order = EffectPlot.order(FACTORS, cells());
        assertEquals(FACTORS.size(), order.size());
        double previous = Double.MAX_VALUE;
        for (int f : order) {
            double m = 0;
            for (List<EffectPlot.Cell> p : cells()) {
                if (p.get(f) instanceof EffectPlot.Effect e) {
                    m = Math.max(m, Math.abs(e.estimate().value()));
                }
            }
            assertTrue(m <= previous + 1e-9, "row order by size");
            previous = m;
        }
    }

    @Test
    void ticksAreRoundAndCoverTheRange() {
        assertArrayEquals(new double[] {-200, 0, 200}, EffectPlot.ticks(-230, 240), 1e-9);
        assertArrayEquals(new double[] {-100, -50, 0, 50, 100}, EffectPlot.ticks(-100, 100), 1e-9);
        assertArrayEquals(new double[] {0, 0.25, 0.5, 0.75, 1}, EffectPlot.ticks(0, 1), 1e-9);
        assertEquals("0.25", EffectPlot.tick(0.25));
        assertEquals("-100", EffectPlot.tick(-100));
    }

    @Test
    void writesAPanelPerConfigurationWithBothLevelNamesTheUnitAndNotReadApartFromZero(@TempDir Path dir)
            throws IOException {
        Path png = dir.resolve("testReward.png");
        EffectPlot.write(png, "Main effects on reward per test run", "effect on the reward per test run (reward units)",
                FACTORS, PANELS, cells());
        assertNotNull(ImageIO.read(png.toFile()));
        String svg = Files.readString(Figures.svgOf(png));
        for (EffectPlot.Factor f : FACTORS) {
            assertTrue(svg.contains(">" + f.name() + ": " + f.first() + " → " + f.second() + "</text>"), f.label());
        }
        for (String p : PANELS) {
            assertTrue(svg.contains(">" + p + "</text>"), p);
        }
        assertTrue(svg.contains(">not read</text>"));
        assertTrue(svg.contains(">undefined (too few settings)</text>"));
        assertTrue(svg.contains("(reward units)"));
        // the same data, the same bytes
        Path again = dir.resolve("again.png");
        EffectPlot.write(again, "Main effects on reward per test run", "effect on the reward per test run (reward units)",
                FACTORS, PANELS, cells());
        assertArrayEquals(Files.readAllBytes(png), Files.readAllBytes(again));
    }
}
