package io.github.conaim.app.report;

import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.results.RunResult;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.ToDoubleFunction;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.internal.chartpart.Chart;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.lines.SeriesLines;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The plots of the reproduction (XChart, headless), each written as PNG and SVG ({@link Figures}):
 * training curves across seeds (thesis Figs. 7.7–7.14) and the salience map and winner over a test
 * run. A training curve takes each seed's mean per window of episodes and draws their mean across
 * seeds with its 95% Student-t interval ({@link AcrossSeeds#seedWindows}); with at most
 * {@value #SEED_LINES_UP_TO} seeds each seed's values are drawn too, as thin lines. Counts are
 * never drawn below 0. Several curves go into panels with shared axes (small multiples), not onto
 * one chart.
 */
public final class Plots {

    /** With this many seeds or fewer, each seed's curve is drawn beside the mean and its interval. */
    public static final int SEED_LINES_UP_TO = 5;

    /** Line colours, readable on white and told apart in print. */
    static final Color[] PALETTE = {
        new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c), new Color(0x9467bd),
        new Color(0xff7f0e), new Color(0x8c564b), new Color(0xe377c2), new Color(0x17becf),
    };
    /** The other panels' means in a comparison, behind a panel's own curve. */
    static final Color REFERENCE = new Color(0xa0a0a0);
    private static final BasicStroke REFERENCE_STROKE = new BasicStroke(1.4f, BasicStroke.CAP_BUTT,
            BasicStroke.JOIN_ROUND, 10f, new float[] {5f, 3f}, 0f);
    /** Legend samples that stand for every panel's colour. */
    static final Color NEUTRAL = new Color(0x555555);
    static final Font PANEL_TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 13);

    private Plots() {
    }

    /** One configuration's (or one action's) curve across seeds. */
    private record Curve(String name, Color colour, List<AcrossSeeds.SeedWindow> windows, int seeds) {
    }

    /**
     * Training reward per window of episodes: the mean across seeds with its 95% interval.
     *
     * @param title  the chart's title
     * @param runs   the seeds of one configuration (at least one)
     * @param window episodes per window
     * @param png    the file to write (and its SVG beside it)
     */
    public static void rewardCurve(String title, List<RunResult> runs, int window, Path png) {
        Plotting.require();
        requireRuns(runs);
        Curve c = new Curve("", PALETTE[0], AcrossSeeds.seedWindows(series(runs, EpisodeMetrics::totalReward),
                window, Double.NEGATIVE_INFINITY), runs.size());
        curves(title, List.of(c), false, Double.NEGATIVE_INFINITY, 1, 900, 420, xTitle("reward", window),
                "reward per episode", png);
    }

    /**
     * Training count of each action per window of episodes, one panel per action with shared axes:
     * the mean across seeds with its 95% interval, clamped at 0.
     *
     * @param title  the chart's title
     * @param runs   the seeds of one configuration (at least one)
     * @param window episodes per window
     * @param png    the file to write (and its SVG beside it)
     */
    public static void actionCurves(String title, List<RunResult> runs, int window, Path png) {
        Plotting.require();
        requireRuns(runs);
        List<String> names = runs.get(0).actionNames();
        List<Curve> curves = new ArrayList<>();
        for (int a = 0; a < names.size(); a++) {
            int index = a;
            curves.add(new Curve(names.get(a), PALETTE[a % PALETTE.length], AcrossSeeds.seedWindows(
                    series(runs, m -> m.actionCount(index)), window, 0.0), runs.size()));
        }
        int columns = curves.size() == 4 ? 2 : Math.min(3, curves.size());
        int cellW = columns == 3 ? 340 : columns == 2 ? 470 : 900;
        curves(title, curves, false, 0.0, columns, cellW, columns == 3 ? 330 : 290,
                xTitle("count", window), "actions per episode (count)", png);
    }

    /**
     * Training reward of several configurations (e.g. the modes of one experiment), one panel each
     * with shared axes, each the mean across its seeds with its 95% interval; the other panels'
     * means are drawn in grey behind each, for comparison.
     *
     * @param title  the chart's title
     * @param groups label → the seeds of one configuration (each at least one), in panel order
     * @param window episodes per window
     * @param png    the file to write (and its SVG beside it)
     */
    public static void rewardComparison(String title, java.util.Map<String, List<RunResult>> groups, int window,
            Path png) {
        Plotting.require();
        if (groups.isEmpty()) {
            throw new IllegalArgumentException("a comparison needs at least one configuration");
        }
        List<Curve> curves = new ArrayList<>();
        int k = 0;
        for (java.util.Map.Entry<String, List<RunResult>> g : groups.entrySet()) {
            requireRuns(g.getValue());
            int n = g.getValue().size();
            curves.add(new Curve(g.getKey() + " (" + n + (n == 1 ? " seed)" : " seeds)"), PALETTE[k++ % PALETTE.length],
                    AcrossSeeds.seedWindows(series(g.getValue(), EpisodeMetrics::totalReward), window,
                            Double.NEGATIVE_INFINITY), n));
        }
        int columns = curves.size() <= 2 ? curves.size() : curves.size() <= 4 ? 2 : 3;
        curves(title, curves, curves.size() > 1, Double.NEGATIVE_INFINITY, columns, columns == 1 ? 900 : 470, 300,
                xTitle("reward", window), "reward per episode", png);
    }

    private static String xTitle(String what, int window) {
        return "training episodes done (each point: the mean " + what + " over a window of " + window
                + (window == 1 ? " episode)" : " episodes)");
    }

    private static void requireRuns(List<RunResult> runs) {
        if (runs.isEmpty()) {
            throw new IllegalArgumentException("a plot needs at least one run");
        }
    }

    private static List<double[]> series(List<RunResult> runs, ToDoubleFunction<EpisodeMetrics> f) {
        List<double[]> out = new ArrayList<>();
        for (RunResult r : runs) {
            out.add(r.train().stream().mapToDouble(f).toArray());
        }
        return out;
    }

    /** Draws each curve in its own panel, all on the same axes, with one legend. */
    private static void curves(String title, List<Curve> curves, boolean others, double floor, int columns,
            int cellW, int cellH, String xTitle, String yTitle, Path png) {
        double xMax = 1;
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        int seeds = 0;
        boolean interval = false;
        for (Curve c : curves) {
            seeds = Math.max(seeds, c.seeds());
            for (AcrossSeeds.SeedWindow w : c.windows()) {
                xMax = Math.max(xMax, w.end());
                for (double v : new double[] {w.mean(), w.low(), w.high()}) {
                    if (Double.isFinite(v)) {
                        lo = Math.min(lo, v);
                        hi = Math.max(hi, v);
                    }
                }
                interval |= !Double.isNaN(w.low());
                if (c.seeds() <= SEED_LINES_UP_TO) {
                    for (double v : w.seeds()) {
                        if (Double.isFinite(v)) {
                            lo = Math.min(lo, v);
                            hi = Math.max(hi, v);
                        }
                    }
                }
            }
        }
        if (Double.isFinite(floor)) {
            lo = floor;
        }
        double[] y = niceRange(lo, hi);
        List<XYChart> panels = new ArrayList<>();
        boolean titled = curves.size() > 1;
        for (int i = 0; i < curves.size(); i++) {
            XYChart chart = panel(titled ? curves.get(i).name() : "", cellW, cellH);
            chart.getStyler().setXAxisMin(0.0);
            chart.getStyler().setXAxisMax(xMax);
            chart.getStyler().setYAxisMin(y[0]);
            chart.getStyler().setYAxisMax(y[1]);
            if (others) {
                for (int j = 0; j < curves.size(); j++) {
                    if (j != i) {
                        addMean(chart, "other " + j, curves.get(j), REFERENCE, REFERENCE_STROKE, false);
                    }
                }
            }
            addCurve(chart, curves.get(i));
            panels.add(chart);
        }
        Color sample = curves.size() == 1 ? curves.get(0).colour() : NEUTRAL;
        List<PanelFigure.LegendItem> legend = new ArrayList<>();
        legend.add(PanelFigure.LegendItem.line(seeds == 1 ? "the seed (one: no interval across seeds)"
                : "mean across seeds", sample, 2.2f));
        if (interval) {
            legend.add(PanelFigure.LegendItem.band("95% interval of the mean (Student t over the seeds)",
                    translucent(sample, 70)));
        }
        if (seeds > 1 && curves.stream().anyMatch(c -> c.seeds() <= SEED_LINES_UP_TO)) {
            legend.add(PanelFigure.LegendItem.line("each seed", translucent(sample, 150), 1f));
        }
        if (others) {
            legend.add(PanelFigure.LegendItem.stroke("the other panels' means", REFERENCE, REFERENCE_STROKE));
        }
        new PanelFigure(title, panels, columns, xTitle, yTitle, legend).write(png);
    }

    /** @return a range from below {@code lo} to above {@code hi} with round ends */
    static double[] niceRange(double lo, double hi) {
        if (!Double.isFinite(lo) || !Double.isFinite(hi)) {
            return new double[] {0, 1};
        }
        double span = hi - lo;
        if (span <= 0) {
            span = Math.max(1, Math.abs(hi));
        }
        double step = niceStep(span / 8);
        double min = Math.floor(lo / step + 1e-9) * step;
        double max = Math.ceil(hi / step - 1e-9) * step;
        if (max <= min) {
            max = min + step;
        }
        return new double[] {min == 0 ? 0.0 : min, max};
    }

    /** @return the least of 1, 2, 2.5, 5 × 10^k that is at least {@code raw} */
    static double niceStep(double raw) {
        double p = Math.pow(10, Math.floor(Math.log10(raw)));
        for (double m : new double[] {1, 2, 2.5, 5, 10}) {
            if (m * p >= raw * (1 - 1e-9)) {
                return m * p;
            }
        }
        return 10 * p;
    }

    /** A panel of a {@link PanelFigure}: the common style, no legend, no axis titles. */
    static XYChart panel(String title, int width, int height) {
        XYChart chart = new XYChartBuilder().width(width).height(height).title(title).build();
        style(chart.getStyler());
        chart.getStyler().setLegendVisible(false);
        chart.getStyler().setAxisTitlesVisible(false);
        chart.getStyler().setChartTitleVisible(!title.isEmpty());
        chart.getStyler().setChartTitleFont(PANEL_TITLE);
        chart.getStyler().setChartPadding(8);
        chart.getStyler().setMarkerSize(5);
        return chart;
    }

    static void style(org.knowm.xchart.style.XYStyler s) {
        s.setChartBackgroundColor(Color.WHITE);
        s.setPlotBackgroundColor(Color.WHITE);
        s.setPlotBorderColor(new Color(0x999999));
        s.setPlotGridLinesColor(new Color(0xe6e6e6));
        s.setPlotGridLinesStroke(new BasicStroke(1f)); // solid: an SVG draws a dashed line dash by dash
        s.setLegendBorderColor(new Color(0xcccccc));
        s.setChartTitleBoxVisible(false);
        s.setChartTitleFont(new Font(Font.SANS_SERIF, Font.BOLD, 15));
        s.setAxisTitleFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        s.setAxisTickLabelsFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        s.setLegendFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        s.setAntiAlias(true);
        s.setDecimalPattern("#,##0.##");
    }

    static Color translucent(Color c, int alpha) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), alpha);
    }

    /** The band of the 95% interval, each seed as a thin line (few seeds), and the mean on top. */
    private static void addCurve(XYChart chart, Curve c) {
        List<AcrossSeeds.SeedWindow> ws = c.windows();
        List<double[]> band = new ArrayList<>();
        for (AcrossSeeds.SeedWindow w : ws) {
            if (!Double.isNaN(w.low())) {
                band.add(new double[] {w.end(), w.low(), w.high()});
            }
        }
        if (!band.isEmpty()) {
            int n = band.size();
            double[] bx = new double[2 * n];
            double[] by = new double[2 * n];
            for (int i = 0; i < n; i++) {
                bx[i] = band.get(i)[0];
                by[i] = band.get(i)[2];
                bx[2 * n - 1 - i] = band.get(i)[0];
                by[2 * n - 1 - i] = band.get(i)[1];
            }
            XYSeries s = chart.addSeries("95% interval", bx, by);
            s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.PolygonArea);
            s.setFillColor(translucent(c.colour(), 70));
            s.setLineStyle(SeriesLines.NONE);
            s.setMarker(SeriesMarkers.NONE);
        }
        if (c.seeds() > 1 && c.seeds() <= SEED_LINES_UP_TO) {
            for (int k = 0; k < c.seeds(); k++) {
                List<double[]> pts = new ArrayList<>();
                for (AcrossSeeds.SeedWindow w : ws) {
                    double v = w.seeds()[k];
                    if (!Double.isNaN(v)) {
                        pts.add(new double[] {w.end(), v});
                    }
                }
                if (pts.isEmpty()) {
                    continue;
                }
                XYSeries s = chart.addSeries("seed " + k, pts.stream().mapToDouble(p -> p[0]).toArray(),
                        pts.stream().mapToDouble(p -> p[1]).toArray());
                s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
                s.setLineColor(translucent(c.colour(), 150));
                s.setLineStyle(new BasicStroke(1f));
                s.setMarker(SeriesMarkers.NONE);
            }
        }
        addMean(chart, "mean", c, c.colour(), new BasicStroke(2.2f), ws.size() <= 30);
    }

    private static void addMean(XYChart chart, String name, Curve c, Color colour, BasicStroke stroke,
            boolean markers) {
        List<AcrossSeeds.SeedWindow> ws = c.windows();
        XYSeries line = chart.addSeries(name, ws.stream().mapToDouble(AcrossSeeds.SeedWindow::end).toArray(),
                ws.stream().mapToDouble(AcrossSeeds.SeedWindow::mean).toArray());
        line.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
        line.setLineColor(colour);
        line.setLineStyle(stroke);
        line.setMarker(markers ? SeriesMarkers.CIRCLE : SeriesMarkers.NONE);
        line.setMarkerColor(colour);
    }

    /** The most seconds of a test run an attention plot draws. */
    static final double ATTENTION_SECONDS = 120;

    /**
     * The salience map and the winner over a test run, as a raster ({@link MapRaster}): one row per
     * sonar direction, each cell coloured by its salience from white at 0 to dark at the run's
     * largest value (negative values white), the winner of each cycle marked by a black bar in its
     * row; the first {@value #ATTENTION_SECONDS} s of the run, in strips of 30 s.
     *
     * @param title the chart's title
     * @param trace the samples of the run, in time order (at least one)
     * @param png   the file to write (and its SVG beside it)
     */
    public static void attention(String title, List<AttentionSample> trace, Path png) {
        Plotting.require();
        if (trace.isEmpty()) {
            throw new IllegalArgumentException("an attention plot needs at least one sample");
        }
        MapRaster.draw(title, new MapRaster.Trace(trace.size(), AttentionSample.SIZE, k -> trace.get(k).tMs(),
                (k, i) -> trace.get(k).salience(i), k -> trace.get(k).winner(), k -> -1),
                new MapRaster.Style(false, "salience map L", null, ATTENTION_SECONDS), png);
    }

    /**
     * Writes {@code chart}, an XChart {@code Chart}, to {@code png} and its SVG beside it, each
     * atomically. The parameter is an {@code Object} so that the classes that draw charts still
     * link without XChart on the class path (the JVM's verifier would otherwise load {@code Chart}
     * to check an argument is one); their entry points can then report a missing XChart with
     * {@link Plotting#require()}.
     */
    static void write(Object chart, Path png) {
        Figures.write((Chart<?, ?>) chart, png);
    }
}
