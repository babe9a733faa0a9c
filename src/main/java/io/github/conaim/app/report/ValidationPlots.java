package io.github.conaim.app.report;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.experiment.validation.ValidationExperiment;
import io.github.conaim.experiment.validation.ValidationMetrics;
import io.github.conaim.experiment.validation.ValidationSample;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The plots of the attentional modules validation (thesis §6.6): a map of the 8 directions over
 * time as a raster (a heat strip per index) with the winner and the Braitenberg robot's direction
 * marked, and the mean
 * attentional course around winners. Same style as {@link Plots}; each plot is written as PNG and
 * SVG, each file atomically.
 */
public final class ValidationPlots {

    /** Plot width, px. */
    public static final int WIDTH = 900;
    /** Height of the course plot, px. */
    public static final int COURSE_HEIGHT = 420;

    private ValidationPlots() {
    }

    /** Seconds of the run in one strip of a map raster. */
    static final double STRIP_S = 30;
    private static final int ROW_H = 13;
    private static final int PX_PER_S = 36;
    private static final int LEFT = 64;
    private static final int STRIP_GAP = 34;

    /**
     * One map over the run as a raster: time left to right in strips of {@link #STRIP_S} s stacked
     * top to bottom, one row per index (0 at the top), each cell coloured by the map's value (the
     * attentional map on a diverging scale around M = 1: red excited, blue inhibited; the salience
     * map from white to dark). The winner of each cycle is marked by a black bar through the
     * middle of its row, and the index nearest the Braitenberg robot (when it is in front) by an
     * orange line along the top of its row. A colour bar gives the scale.
     *
     * @param title  the figure's title
     * @param result the run
     * @param kind   the map to draw (SALIENCE or ATTENTIONAL are the usual ones)
     * @param png    the file to write (and its SVG beside it)
     */
    public static void map(String title, ValidationExperiment.Result result, MapKind kind, Path png) {
        Plotting.require();
        List<ValidationSample> trace = result.trace();
        if (trace.isEmpty()) {
            throw new IllegalArgumentException("a map plot needs at least one sample");
        }
        int size = result.initialM().length;
        boolean centred = kind == MapKind.ATTENTIONAL;
        // the scale: the attentional map from its lowest value through 1 to its highest, each side on
        // its own extent; the salience map from 0 to its highest
        double lowest = 1;
        double highest = centred ? 1 : 0;
        for (ValidationSample s : trace) {
            for (int i = 0; i < size; i++) {
                double v = s.value(kind, i);
                if (!Double.isNaN(v)) {
                    lowest = Math.min(lowest, v);
                    highest = Math.max(highest, v);
                }
            }
        }
        double below = 1 - lowest > 1e-12 ? 1 - lowest : 1;
        double above = centred ? (highest - 1 > 1e-12 ? highest - 1 : 1) : (highest > 0 ? highest : 1);
        long step = trace.size() > 1 ? Math.max(1, trace.get(1).tMs() - trace.get(0).tMs()) : 100;
        double endS = (trace.get(trace.size() - 1).tMs() + step) / 1000.0;
        int strips = Math.max(1, (int) Math.ceil(endS / STRIP_S - 1e-9));
        double stripS = Math.min(STRIP_S, endS);
        int plotW = (int) Math.ceil(stripS * PX_PER_S);
        int stripH = size * ROW_H;
        int top = 58;
        int width = LEFT + plotW + 30;
        int legendTop = top + strips * (stripH + STRIP_GAP) + 6;
        int height = legendTop + 64;
        String what = centred ? "attentional map M" : "salience map L";
        Figures.write(png, width, height, g -> {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            g.setColor(INK);
            g.setFont(TITLE_FONT);
            g.drawString(title, 16, 22);
            g.setFont(SMALL_FONT);
            g.setColor(GREY);
            g.drawString("rows: sonar index, 0 = +90° (left) at the top ... " + (size - 1) + " = -90° (right);"
                    + " time runs left to right, " + fmt(stripS) + " s per strip", 16, 40);
            for (int st = 0; st < strips; st++) {
                int y0 = top + st * (stripH + STRIP_GAP);
                double t0 = st * stripS;
                drawStrip(g, trace, kind, size, y0, t0, stripS, step, plotW, below, above);
            }
            drawLegend(g, plotW, legendTop, centred, below, above, what);
        });
    }

    /** Draws one strip of a map plot: the cells, the winner and robot marks, the frame and the axes. */
    private static void drawStrip(java.awt.Graphics2D g, List<ValidationSample> trace, MapKind kind, int size, int y0,
            double t0, double stripS, long step, int plotW, double below, double above) {
        int stripH = size * ROW_H;
        boolean centred = kind == MapKind.ATTENTIONAL;
        for (int k = 0; k < trace.size(); k++) {
            ValidationSample s = trace.get(k);
            double ts = s.tMs() / 1000.0;
            if (ts < t0 - 1e-9 || ts >= t0 + stripS - 1e-9) {
                continue;
            }
            double x = LEFT + (ts - t0) * PX_PER_S;
            double w = step / 1000.0 * PX_PER_S;
            for (int i = 0; i < size; i++) {
                double v = s.value(kind, i);
                g.setColor(Double.isNaN(v) ? MISSING : centred
                        ? diverging(v < 1 ? (v - 1.0) / below : (v - 1.0) / above) : sequential(v / above));
                g.fill(new Rectangle2D.Double(x, y0 + i * ROW_H, w + 0.02, ROW_H));
            }
        }
        // the marks, each run of cycles with the same index as one bar
        for (int mark = 0; mark < 2; mark++) {
            boolean robot = mark == 0;
            int runIndex = -1;
            double runStart = 0;
            double runEnd = 0;
            for (int k = 0; k <= trace.size(); k++) {
                ValidationSample s = k < trace.size() ? trace.get(k) : null;
                double ts = s == null ? Double.NaN : s.tMs() / 1000.0;
                boolean inStrip = s != null && ts >= t0 - 1e-9 && ts < t0 + stripS - 1e-9;
                int index = !inStrip ? -1 : robot ? s.robotIndex() : s.winner();
                double x = inStrip ? LEFT + (ts - t0) * PX_PER_S : 0;
                if (index >= 0 && index == runIndex && Math.abs(x - runEnd) < 1e-6) {
                    runEnd = x + step / 1000.0 * PX_PER_S;
                    continue;
                }
                if (runIndex >= 0) {
                    g.setColor(robot ? ROBOT : Color.BLACK);
                    g.fill(robot ? new Rectangle2D.Double(runStart, y0 + runIndex * ROW_H, runEnd - runStart, 2.5)
                            : new Rectangle2D.Double(runStart, y0 + runIndex * ROW_H + ROW_H / 2.0 - 2,
                                    runEnd - runStart, 4));
                }
                runIndex = index;
                runStart = x;
                runEnd = x + step / 1000.0 * PX_PER_S;
            }
        }
        g.setColor(GREY);
        g.setStroke(new BasicStroke(1f));
        g.draw(new Rectangle2D.Double(LEFT, y0, plotW, stripH));
        g.setFont(SMALL_FONT);
        java.awt.FontMetrics fm = g.getFontMetrics();
        for (int i = 0; i < size; i++) {
            String lab = Integer.toString(i);
            g.setColor(INK);
            g.drawString(lab, LEFT - 6 - fm.stringWidth(lab), y0 + i * ROW_H + ROW_H / 2 + fm.getAscent() / 2 - 1);
        }
        for (int sec = 0; sec <= (int) Math.round(stripS); sec += 5) {
            double x = LEFT + sec * PX_PER_S;
            g.setColor(INK);
            g.draw(new Line2D.Double(x, y0 + stripH, x, y0 + stripH + 4));
            String lab = fmt(t0 + sec);
            g.drawString(lab, (float) (x - fm.stringWidth(lab) / 2.0), y0 + stripH + 16);
        }
    }

    /** Draws a map plot's time axis title, colour bar and marks legend. */
    private static void drawLegend(java.awt.Graphics2D g, int plotW, int legendTop, boolean centred, double below,
            double above, String what) {
        g.setFont(TEXT_FONT);
        g.setColor(INK);
        java.awt.FontMetrics fm = g.getFontMetrics();
        String axis = "simulated time, s";
        g.drawString(axis, LEFT + plotW / 2 - fm.stringWidth(axis) / 2, legendTop + 8);
        // the colour bar and the marks
        int bx = LEFT;
        int by = legendTop + 24;
        int bw = 220;
        for (int k = 0; k < bw; k++) {
            double f = (double) k / (bw - 1);
            g.setColor(centred ? diverging(2 * f - 1) : sequential(f));
            g.fill(new Rectangle2D.Double(bx + k, by, 1.02, 12));
        }
        g.setColor(GREY);
        g.draw(new Rectangle2D.Double(bx, by, bw, 12));
        g.setFont(SMALL_FONT);
        java.awt.FontMetrics sm = g.getFontMetrics();
        String lo = centred ? fmt(1 - below) : "0";
        String hi = fmt(centred ? 1 + above : above);
        g.setColor(INK);
        g.drawString(lo, bx, by + 26);
        g.drawString(hi, bx + bw - sm.stringWidth(hi), by + 26);
        if (centred) {
            g.drawString("1", bx + bw / 2 - sm.stringWidth("1") / 2, by + 26);
        }
        String scaleText = what + (centred ? " (blue inhibited, red excited)" : "");
        g.drawString(scaleText, bx + bw + 10, by + 10);
        int mx = bx + bw + 20 + sm.stringWidth(scaleText);
        g.setColor(Color.BLACK);
        g.fill(new Rectangle2D.Double(mx, by + 4, 22, 4));
        g.setColor(INK);
        g.drawString("winner", mx + 28, by + 10);
        int rx = mx + 40 + sm.stringWidth("winner");
        g.setColor(ROBOT);
        g.fill(new Rectangle2D.Double(rx, by + 4, 22, 2.5));
        g.setColor(INK);
        g.drawString("the Braitenberg robot's direction (ground truth)", rx + 28, by + 10);
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? String.format(Locale.ROOT, "%d", (long) v) : String.format(Locale.ROOT, "%.3g", v);
    }

    /** f in [-1, 1]: blue, white at 0, red. */
    static Color diverging(double f) {
        double x = Math.max(-1, Math.min(1, f));
        Color end = x < 0 ? new Color(0x21, 0x66, 0xac) : new Color(0xb2, 0x18, 0x2b);
        double a = Math.abs(x);
        return mix(Color.WHITE, end, a);
    }

    /** f in [0, 1]: white to dark blue-green. */
    static Color sequential(double f) {
        double x = Math.max(0, Math.min(1, f));
        return x < 0.5 ? mix(Color.WHITE, new Color(0x41, 0xb6, 0xc4), x * 2)
                : mix(new Color(0x41, 0xb6, 0xc4), new Color(0x0c, 0x2c, 0x84), (x - 0.5) * 2);
    }

    private static Color mix(Color a, Color b, double f) {
        return new Color((int) Math.round(a.getRed() + (b.getRed() - a.getRed()) * f),
                (int) Math.round(a.getGreen() + (b.getGreen() - a.getGreen()) * f),
                (int) Math.round(a.getBlue() + (b.getBlue() - a.getBlue()) * f));
    }

    private static final Color INK = new Color(0x22, 0x22, 0x22);
    private static final Color GREY = new Color(0x77, 0x77, 0x77);
    private static final Color MISSING = new Color(0xdd, 0xdd, 0xdd);
    private static final Color ROBOT = new Color(255, 140, 0);
    private static final java.awt.Font TITLE_FONT = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.BOLD, 15);
    private static final java.awt.Font TEXT_FONT = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 12);
    private static final java.awt.Font SMALL_FONT = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 11);

    /** δ(Δ) of SPEC §5 at a real-valued Δ (the course's own method takes whole milliseconds). */
    private static double amplitude(ExponentialInhibitionOfReturn course, IorParameters ior, double d) {
        long excEnd = ior.preMs() + ior.excitationMs();
        if (d < ior.preMs() || d > ior.courseMs()) {
            return 0.0;
        }
        return d <= excEnd ? course.kernel(d - ior.preMs()) : -course.kernel(d - excEnd);
    }

    /**
     * The attentional map at each recorded winner's index, averaged over the winners, against the
     * time since it fired: one panel per direction score, with shared axes, each holding that score's
     * runs (IOR on as a line, the IOR-off control as a line with a marker every half second, so that it
     * shows where it lies on SPEC §5's course of a lone winner, 1 + δ(Δ), the thin dark line drawn
     * over both in every panel).
     *
     * @param title the chart's title
     * @param runs  the runs to draw, labelled by their settings
     * @param ior   the course parameters of the lone-winner reference
     * @param png   the file to write (and its SVG beside it)
     */
    public static void course(String title, List<ValidationExperiment.Result> runs, IorParameters ior, Path png) {
        Plotting.require();
        if (runs.isEmpty()) {
            throw new IllegalArgumentException("a course plot needs at least one run");
        }
        ExponentialInhibitionOfReturn reference = new ExponentialInhibitionOfReturn(ior);
        // the lone winner at 10 ms steps plus its exact peaks
        double peakX = Math.log(ior.tauMMs() / ior.tauSMs()) * ior.tauMMs() * ior.tauSMs() / (ior.tauMMs() - ior.tauSMs());
        java.util.TreeSet<Double> at = new java.util.TreeSet<>();
        for (long d = 0; d <= ior.courseMs(); d += 10) {
            at.add((double) d);
        }
        at.add(ior.preMs() + peakX);
        at.add(ior.preMs() + ior.excitationMs() + peakX);
        double[] x = new double[at.size()];
        double[] y = new double[at.size()];
        int p = 0;
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (double d : at) {
            x[p] = d / 1000.0;
            y[p] = 1.0 + amplitude(reference, ior, d);
            lo = Math.min(lo, y[p]);
            hi = Math.max(hi, y[p]);
            p++;
        }
        java.util.Map<String, List<ValidationExperiment.Result>> byScore = new java.util.LinkedHashMap<>();
        for (ValidationExperiment.Result r : runs) {
            byScore.computeIfAbsent(r.settings().score().toString(), k -> new ArrayList<>()).add(r);
            for (double v : r.metrics().courseMean()) {
                if (Double.isFinite(v) && r.metrics().courseWinners() > 0) {
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
            }
        }
        double[] range = Plots.niceRange(lo, hi);
        int columns = Math.min(2, byScore.size());
        List<XYChart> panels = new ArrayList<>();
        for (java.util.Map.Entry<String, List<ValidationExperiment.Result>> e : byScore.entrySet()) {
            List<String> counts = new ArrayList<>();
            for (ValidationExperiment.Result r : e.getValue()) {
                counts.add(String.format(Locale.ROOT, "IOR %s: %d winners", r.settings().ior() ? "on" : "off",
                        r.metrics().courseWinners()));
            }
            XYChart chart = Plots.panel(e.getKey() + " (" + String.join(", ", counts) + ")", columns == 1 ? 900 : 470,
                    360);
            chart.getStyler().setXAxisMin(0.0);
            chart.getStyler().setXAxisMax(ior.courseMs() / 1000.0);
            chart.getStyler().setYAxisMin(range[0]);
            chart.getStyler().setYAxisMax(range[1]);
            chart.getStyler().setXAxisDecimalPattern("0.#");
            chart.getStyler().setMarkerSize(5);
            for (ValidationExperiment.Result run : e.getValue()) {
                addRun(chart, run);
            }
            // the reference last and thin, so that it never hides a run's line
            XYSeries lone = chart.addSeries("a lone winner", x, y);
            lone.setLineColor(LONE);
            lone.setLineStyle(LONE_STROKE);
            lone.setMarker(SeriesMarkers.NONE);
            panels.add(chart);
        }
        List<PanelFigure.LegendItem> legend = List.of(
                PanelFigure.LegendItem.line("IOR on: mean over its winners", IOR_ON, 2.2f),
                new PanelFigure.LegendItem("IOR off (control): mean over its winners", IOR_OFF, new BasicStroke(1.6f),
                        false, SeriesMarkers.SQUARE),
                PanelFigure.LegendItem.stroke("a lone winner, 1 + δ(Δ) (SPEC §5)", LONE, LONE_STROKE));
        // (a dash pattern would not show: the reference is drawn in 10 ms segments of about a pixel)
        new PanelFigure(title, panels, columns, "time since the winner fired, s",
                "attentional map M at the winner's index", List.of(legend), 6).write(png);
    }

    /** Adds a run's mean course to a panel: a line, and for the control a marker every half second. */
    private static void addRun(XYChart chart, ValidationExperiment.Result run) {
        ValidationMetrics m = run.metrics();
        if (m.courseWinners() == 0) {
            return;
        }
        double[] mean = m.courseMean();
        double[] rx = new double[mean.length];
        for (int j = 0; j < mean.length; j++) {
            rx[j] = j * m.periodMs() / 1000.0;
        }
        boolean on = run.settings().ior();
        XYSeries s = chart.addSeries("IOR " + (on ? "on" : "off"), rx, mean);
        s.setLineColor(on ? IOR_ON : IOR_OFF);
        s.setLineStyle(new BasicStroke(on ? 2.2f : 1.6f));
        s.setMarker(SeriesMarkers.NONE);
        if (!on) { // a marker every half second, so that the reference line shows between them
            int every = (int) Math.max(1, Math.round(500.0 / m.periodMs()));
            int k = (mean.length + every - 1) / every;
            double[] mx = new double[k];
            double[] my = new double[k];
            for (int j = 0; j < k; j++) {
                mx[j] = rx[j * every];
                my[j] = mean[j * every];
            }
            XYSeries marks = chart.addSeries("IOR off, markers", mx, my);
            marks.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            marks.setMarker(SeriesMarkers.SQUARE);
            marks.setMarkerColor(IOR_OFF);
        }
    }

    private static final Color IOR_ON = Plots.PALETTE[0];
    private static final Color IOR_OFF = Plots.PALETTE[1];
    private static final Color LONE = new Color(70, 70, 70);
    private static final BasicStroke LONE_STROKE = new BasicStroke(1.2f);
}
