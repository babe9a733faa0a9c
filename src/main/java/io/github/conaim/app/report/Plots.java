package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.AttentionSample;
import io.github.conaim.experiment.EpisodeMetrics;
import io.github.conaim.experiment.RunResult;
import io.github.conaim.experiment.WindowStatistics;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.ToDoubleFunction;
import javax.imageio.ImageIO;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.VectorGraphicsEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.internal.chartpart.Chart;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The PNG plots of the reproduction (XChart, headless): training curves as mean ± std per window
 * of episodes (thesis Figs. 7.7–7.14), and the salience map and winner over a test run. The seeds of
 * a configuration are pooled per window ({@link AcrossSeeds#pooledWindows}). Each file is written
 * atomically.
 */
public final class Plots {

    /** Width of the curve plots, px. */
    public static final int WIDTH = 900;
    /** Height of the curve plots, px. */
    public static final int HEIGHT = 500;

    /** Line colours, readable on white and told apart in print. */
    static final Color[] PALETTE = {
        new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c), new Color(0x9467bd),
        new Color(0xff7f0e), new Color(0x8c564b), new Color(0xe377c2), new Color(0x17becf),
    };

    private Plots() {
    }

    /**
     * Training reward per window of episodes, mean ± std band, seeds pooled.
     *
     * @param title  the chart's title
     * @param runs   the seeds of one configuration (at least one)
     * @param window episodes per window
     * @param png    the file to write
     */
    public static void rewardCurve(String title, List<RunResult> runs, int window, Path png) {
        Plotting.require();
        requireRuns(runs);
        XYChart chart = curveChart(title, "reward per episode", runs.size(), window);
        addBand(chart, "reward", PALETTE[0], series(runs, EpisodeMetrics::totalReward), window);
        write(chart, png);
    }

    /**
     * Training count of each action per window of episodes, one line per action with its ± std band,
     * seeds pooled.
     *
     * @param title  the chart's title
     * @param runs   the seeds of one configuration (at least one)
     * @param window episodes per window
     * @param png    the file to write
     */
    public static void actionCurves(String title, List<RunResult> runs, int window, Path png) {
        Plotting.require();
        requireRuns(runs);
        XYChart chart = curveChart(title, "actions per episode", runs.size(), window);
        List<String> names = runs.get(0).actionNames();
        for (int a = 0; a < names.size(); a++) {
            int index = a;
            addBand(chart, names.get(a), PALETTE[a % PALETTE.length], series(runs, m -> m.actionCount(index)), window);
        }
        write(chart, png);
    }

    /**
     * Training reward of several configurations on one chart (e.g. the modes of one experiment),
     * each as mean ± std per window with its seeds pooled.
     *
     * @param title  the chart's title
     * @param groups label → the seeds of one configuration (each at least one), in legend order
     * @param window episodes per window
     * @param png    the file to write
     */
    public static void rewardComparison(String title, java.util.Map<String, List<RunResult>> groups, int window,
            Path png) {
        Plotting.require();
        if (groups.isEmpty()) {
            throw new IllegalArgumentException("a comparison needs at least one configuration");
        }
        int seeds = groups.values().stream().mapToInt(List::size).max().orElse(1);
        XYChart chart = curveChart(title, "reward per episode", seeds, window);
        int k = 0;
        for (java.util.Map.Entry<String, List<RunResult>> g : groups.entrySet()) {
            requireRuns(g.getValue());
            addBand(chart, g.getKey(), PALETTE[k++ % PALETTE.length], series(g.getValue(),
                    EpisodeMetrics::totalReward), window, 28); // lighter: the bands overlap
        }
        write(chart, png);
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

    private static XYChart curveChart(String title, String yTitle, int seeds, int window) {
        XYChart chart = new XYChartBuilder().width(WIDTH).height(HEIGHT).title(title)
                .xAxisTitle("training episodes done (each point: a window of " + window + " episodes"
                        + (seeds > 1 ? ", " + seeds + " seeds pooled" : "") + "; line: mean, band: ± 1 std)")
                .yAxisTitle(yTitle).build();
        style(chart.getStyler());
        chart.getStyler().setLegendPosition(Styler.LegendPosition.OutsideE);
        chart.getStyler().setXAxisMin(0.0); // round tick labels: episodes done, from none
        return chart;
    }

    static void style(org.knowm.xchart.style.XYStyler s) {
        s.setChartBackgroundColor(Color.WHITE);
        s.setPlotBackgroundColor(Color.WHITE);
        s.setPlotBorderColor(new Color(0x999999));
        s.setPlotGridLinesColor(new Color(0xe6e6e6));
        s.setLegendBorderColor(new Color(0xcccccc));
        s.setChartTitleBoxVisible(false);
        s.setChartTitleFont(new Font(Font.SANS_SERIF, Font.BOLD, 15));
        s.setAxisTitleFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        s.setAxisTickLabelsFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        s.setLegendFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        s.setAntiAlias(true);
        s.setDecimalPattern("#,##0.##");
    }

    /** Adds a window-mean line at each window's last episode and a translucent ± std band. */
    private static void addBand(XYChart chart, String name, Color color, List<double[]> series, int size) {
        addBand(chart, name, color, series, size, 50);
    }

    private static void addBand(XYChart chart, String name, Color color, List<double[]> series, int size,
            int bandAlpha) {
        List<WindowStatistics.Window> windows = AcrossSeeds.pooledWindows(series, size);
        int longest = series.stream().mapToInt(s -> s.length).max().orElse(0);
        int n = windows.size();
        double[] x = new double[n];
        double[] mean = new double[n];
        double[] bandX = new double[2 * n];
        double[] bandY = new double[2 * n];
        for (int i = 0; i < n; i++) {
            WindowStatistics.Window w = windows.get(i);
            // a window [first, first + size) is drawn at its end: the episodes done by then
            x[i] = w.first() + Math.min(size, longest - w.first());
            mean[i] = w.mean();
            bandX[i] = x[i];
            bandY[i] = w.mean() + w.std();
            bandX[2 * n - 1 - i] = x[i];
            bandY[2 * n - 1 - i] = w.mean() - w.std();
        }
        XYSeries band = chart.addSeries(name + " ± std", bandX, bandY);
        band.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.PolygonArea);
        band.setFillColor(new Color(color.getRed(), color.getGreen(), color.getBlue(), bandAlpha));
        band.setLineColor(new Color(0, 0, 0, 0));
        band.setMarker(SeriesMarkers.NONE);
        band.setShowInLegend(false);
        XYSeries line = chart.addSeries(name, x, mean);
        line.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
        line.setLineColor(color);
        line.setLineStyle(new BasicStroke(2f));
        // markers help read a few windows and clutter many
        line.setMarker(n <= 30 ? SeriesMarkers.CIRCLE : SeriesMarkers.NONE);
        line.setMarkerColor(color);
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
        XYChart chart = new XYChartBuilder().width(WIDTH).height(560).title(title)
                .xAxisTitle(String.format(java.util.Locale.ROOT,
                        "simulated time, s (row height: salience, full row = %.3g)", max))
                .yAxisTitle("sonar index").build();
        style(chart.getStyler());
        chart.getStyler().setLegendPosition(Styler.LegendPosition.OutsideE);
        chart.getStyler().setYAxisMin(-0.6);
        chart.getStyler().setYAxisMax(AttentionSample.SIZE - 0.4);
        chart.getStyler().setYAxisDecimalPattern("0");
        chart.getStyler().setYAxisTickMarkSpacingHint(20);
        for (int i = 0; i < AttentionSample.SIZE; i++) {
            double[] lo = new double[n];
            double[] hi = new double[n];
            for (int k = 0; k < n; k++) {
                lo[k] = i - 0.45;
                hi[k] = i - 0.45 + scale * trace.get(k).salience(i);
            }
            double[] px = new double[2 * n];
            double[] py = new double[2 * n];
            for (int k = 0; k < n; k++) {
                px[k] = t[k];
                py[k] = hi[k];
                px[2 * n - 1 - k] = t[k];
                py[2 * n - 1 - k] = lo[k];
            }
            Color c = PALETTE[i % PALETTE.length];
            XYSeries row = chart.addSeries("salience " + i, px, py);
            row.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.PolygonArea);
            row.setFillColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 150));
            row.setLineColor(c);
            row.setLineStyle(new BasicStroke(0.8f));
            row.setMarker(SeriesMarkers.NONE);
            row.setShowInLegend(false); // the y axis names the rows
        }
        addWinner(chart, trace, t);
        write(chart, png);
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
     * Renders {@code chart}, an XChart {@code Chart}, to PNG bytes. The parameter is an
     * {@code Object} so that the classes that draw charts still link without XChart on the class
     * path (the JVM's verifier would otherwise load {@code Chart} to check an argument is one); their
     * entry points can then report a missing XChart with {@link Plotting#require()}.
     */
    static byte[] png(Object chart) {
        BufferedImage image = BitmapEncoder.getBufferedImage((Chart<?, ?>) chart);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(image, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot encode a PNG: " + e.getMessage(), e);
        }
        return out.toByteArray();
    }

    /** Renders {@code chart}, an XChart {@code Chart}, to SVG bytes (an {@code Object}: see {@link #png}). */
    static byte[] svg(Object chart) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            VectorGraphicsEncoder.saveVectorGraphic((Chart<?, ?>) chart, out,
                    VectorGraphicsEncoder.VectorGraphicsFormat.SVG);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot encode an SVG: " + e.getMessage(), e);
        }
        return out.toByteArray();
    }

    /** Writes {@code chart}, an XChart {@code Chart}, to {@code file} atomically (see {@link #png}). */
    static void write(Object chart, Path file) {
        AtomicFiles.writeBytes(file, png(chart));
    }
}
