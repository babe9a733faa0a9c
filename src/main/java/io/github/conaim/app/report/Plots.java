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

    /** Width of the attention plot, px. */
    public static final int WIDTH = 900;
    /** Height of the attention plot, px. */
    public static final int HEIGHT = 560;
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

    /**
     * The salience map and the winner over a test run: the 8 salience values as 8 stacked rows
     * (row i drawn between i − 0.45 and i + 0.45, scaled by the run's largest salience) and the
     * winner's index as a step line across them (absent where there is no winner).
     *
     * @param title the chart's title
     * @param trace the samples of the run, in time order (at least one)
     * @param png   the file to write
     */
    public static void attention(String title, List<AttentionSample> trace, Path png) {
        Plotting.require();
        if (trace.isEmpty()) {
            throw new IllegalArgumentException("an attention plot needs at least one sample");
        }
        int n = trace.size();
        double max = 0;
        for (AttentionSample s : trace) {
            for (int i = 0; i < AttentionSample.SIZE; i++) {
                max = Math.max(max, s.salience(i));
            }
        }
        double scale = max > 0 ? 0.9 / max : 0;
        double[] t = new double[n];
        for (int k = 0; k < n; k++) {
            t[k] = trace.get(k).tMs() / 1000.0;
        }
        XYChart chart = new XYChartBuilder().width(WIDTH).height(HEIGHT).title(title)
                .xAxisTitle(String.format(java.util.Locale.ROOT,
                        "simulated time, s (row height: salience, full row = %.3g)", max))
                .yAxisTitle("sonar index (0 = +90° left ... 7 = -90° right)").build();
        style(chart.getStyler());
        chart.getStyler().setLegendPosition(Styler.LegendPosition.OutsideS);
        chart.getStyler().setLegendLayout(Styler.LegendLayout.Horizontal);
        chart.getStyler().setYAxisMin(-0.6);
        chart.getStyler().setYAxisMax(AttentionSample.SIZE - 0.4);
        chart.getStyler().setYAxisDecimalPattern("0");
        chart.getStyler().setYAxisTickMarkSpacingHint(20);
        for (int i = 0; i < AttentionSample.SIZE; i++) {
            double[] top = new double[n];
            for (int k = 0; k < n; k++) {
                top[k] = i - 0.45 + scale * trace.get(k).salience(i);
            }
            row(chart, "salience " + i, t, top, i - 0.45, PALETTE[i % PALETTE.length], 150, 0.8f);
            chart.getSeriesMap().get("salience " + i).setShowInLegend(false); // the y axis names the rows
        }
        addWinner(chart, trace, t);
        write(chart, png);
    }

    /** Most points of a row drawn: longer traces keep each stretch's least and greatest value. */
    static final int ROW_POINTS = 1600;

    /**
     * Adds one row of a map plot: the area between {@code base} and {@code top} over {@code t},
     * filled and outlined in {@code c}. A trace of more than {@value #ROW_POINTS} samples (more
     * than the plot has pixels across) is drawn as its envelope: each of {@code ROW_POINTS / 2}
     * stretches by its least and greatest value, in time order.
     */
    static void row(XYChart chart, String name, double[] t, double[] top, double base, Color c, int alpha,
            float width) {
        double[][] e = envelope(t, top, ROW_POINTS);
        int m = e[0].length;
        double[] px = new double[m + 2];
        double[] py = new double[m + 2];
        System.arraycopy(e[0], 0, px, 0, m);
        System.arraycopy(e[1], 0, py, 0, m);
        px[m] = e[0][m - 1];
        py[m] = base;
        px[m + 1] = e[0][0];
        py[m + 1] = base;
        XYSeries row = chart.addSeries(name, px, py);
        row.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.PolygonArea);
        row.setFillColor(translucent(c, alpha));
        row.setLineColor(c);
        row.setLineStyle(new BasicStroke(width));
        row.setMarker(SeriesMarkers.NONE);
    }

    /** @return {x, y} of at most {@code max} points: the series itself, or each stretch's extremes */
    static double[][] envelope(double[] x, double[] y, int max) {
        int n = x.length;
        if (n <= max) {
            return new double[][] {x.clone(), y.clone()};
        }
        int buckets = max / 2;
        double[] ox = new double[2 * buckets];
        double[] oy = new double[2 * buckets];
        int o = 0;
        for (int b = 0; b < buckets; b++) {
            int from = (int) ((long) b * n / buckets);
            int to = (int) ((long) (b + 1) * n / buckets);
            int lo = from;
            int hi = from;
            for (int k = from; k < to; k++) {
                if (y[k] < y[lo]) {
                    lo = k;
                }
                if (y[k] > y[hi]) {
                    hi = k;
                }
            }
            int first = Math.min(lo, hi);
            int second = Math.max(lo, hi);
            ox[o] = x[first];
            oy[o++] = y[first];
            ox[o] = x[second];
            oy[o++] = y[second];
        }
        return new double[][] {ox, oy};
    }

    /** The winner as a step line; each stretch without a winner breaks it into a new segment. */
    private static void addWinner(XYChart chart, List<AttentionSample> trace, double[] t) {
        int[] winners = new int[trace.size()];
        for (int k = 0; k < winners.length; k++) {
            winners[k] = trace.get(k).winner();
        }
        addWinnerLine(chart, winners, t, 1.6f);
    }

    /**
     * Adds the winner index over time as a black step line, broken where a cycle has no winner
     * (index −1); the last winner is held until the cycle that lost it.
     *
     * @param winners the winner of each cycle, −1 for none
     * @param t       the time of each cycle
     * @param width   the line's width
     */
    static void addWinnerLine(XYChart chart, int[] winners, double[] t, float width) {
        List<double[]> xs = new ArrayList<>();
        List<double[]> ys = new ArrayList<>();
        List<Double> x = new ArrayList<>();
        List<Double> y = new ArrayList<>();
        for (int k = 0; k <= winners.length; k++) {
            boolean has = k < winners.length && winners[k] >= 0;
            if (has) {
                x.add(t[k]);
                y.add((double) winners[k]);
            }
            if (!has && !x.isEmpty()) {
                if (k < winners.length) {
                    x.add(t[k]);
                    y.add(y.get(y.size() - 1));
                }
                xs.add(x.stream().mapToDouble(Double::doubleValue).toArray());
                ys.add(y.stream().mapToDouble(Double::doubleValue).toArray());
                x.clear();
                y.clear();
            }
        }
        for (int s = 0; s < xs.size(); s++) {
            double[] sx = xs.get(s);
            double[] sy = ys.get(s);
            if (sx.length == 1) {
                sx = new double[] {sx[0], sx[0]};
                sy = new double[] {sy[0], sy[0]};
            }
            XYSeries w = chart.addSeries(s == 0 ? "winner" : "winner " + s, sx, sy);
            w.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Step);
            w.setLineColor(Color.BLACK);
            w.setLineStyle(new BasicStroke(width));
            w.setMarker(SeriesMarkers.NONE);
            w.setShowInLegend(s == 0);
        }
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
