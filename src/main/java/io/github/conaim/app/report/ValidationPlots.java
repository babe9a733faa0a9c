package io.github.conaim.app.report;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.experiment.validation.ValidationExperiment;
import io.github.conaim.experiment.validation.ValidationMetrics;
import io.github.conaim.experiment.validation.ValidationSample;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import java.awt.BasicStroke;
import java.awt.Color;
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

    /**
     * One map over the run as a raster: time left to right in strips of {@link MapRaster#STRIP_S} s stacked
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
        int size = result.initialM().length;
        boolean centred = kind == MapKind.ATTENTIONAL;
        MapRaster.draw(title, new MapRaster.Trace(trace.size(), size, k -> trace.get(k).tMs(),
                (k, i) -> trace.get(k).value(kind, i), k -> trace.get(k).winner(), k -> trace.get(k).robotIndex()),
                new MapRaster.Style(centred, centred ? "attentional map M" : "salience map L",
                        "the Braitenberg robot's direction (ground truth)", Double.POSITIVE_INFINITY), png);
    }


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
