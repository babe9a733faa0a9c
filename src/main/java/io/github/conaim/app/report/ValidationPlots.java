package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.experiment.ValidationExperiment;
import io.github.conaim.experiment.ValidationMetrics;
import io.github.conaim.experiment.ValidationSample;
import io.github.conaim.experiment.ValidationSample.MapKind;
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
 * time as 8 stacked rows with the winner and the Braitenberg robot's direction, and the mean
 * attentional course around winners. Same style as {@link Plots}; each plot is written as PNG and
 * SVG, each file atomically.
 */
public final class ValidationPlots {

    /** Plot width, px. */
    public static final int WIDTH = 900;
    /** Height of a map plot, px. */
    public static final int MAP_HEIGHT = 520;
    /** Height of the course plot, px. */
    public static final int COURSE_HEIGHT = 420;

    private ValidationPlots() {
    }

    /**
     * One map over the run as 8 stacked rows, the winner's index as a step line, and the index
     * nearest the Braitenberg robot (when it is in front) as grey dots. The salience map's rows
     * rise from i − 0.45 in proportion to the run's largest value; the attentional map's rows are
     * centred on i at M = 1 and swing ±0.45 for the run's largest |M − 1|.
     *
     * @param title  the chart's title
     * @param result the run
     * @param kind   the map to draw (SALIENCE or ATTENTIONAL are the usual ones)
     * @param png    the file to write
     */
    public static void map(String title, ValidationExperiment.Result result, MapKind kind, Path png) {
        Plotting.require();
        List<ValidationSample> trace = result.trace();
        if (trace.isEmpty()) {
            throw new IllegalArgumentException("a map plot needs at least one sample");
        }
        int n = trace.size();
        int size = result.initialM().length;
        boolean centred = kind == MapKind.ATTENTIONAL;
        double extent = 0;
        for (ValidationSample s : trace) {
            for (int i = 0; i < size; i++) {
                double v = s.value(kind, i);
                if (!Double.isNaN(v)) {
                    extent = Math.max(extent, centred ? Math.abs(v - 1.0) : v);
                }
            }
        }
        double scale = extent > 0 ? (centred ? 0.45 : 0.9) / extent : 0;
        double[] t = new double[n];
        for (int k = 0; k < n; k++) {
            t[k] = trace.get(k).tMs() / 1000.0;
        }
        String axis = centred
                ? String.format(Locale.ROOT, "simulated time, s (rows centred on M = 1; half a row = |M - 1| of %.3g)", extent)
                : String.format(Locale.ROOT, "simulated time, s (row height: %s, full row = %.3g)", kind.label(), extent);
        XYChart chart = new XYChartBuilder().width(WIDTH).height(MAP_HEIGHT).title(title).xAxisTitle(axis)
                .yAxisTitle("sonar index (0 = +90° left ... 7 = -90° right)").build();
        Plots.style(chart.getStyler());
        chart.getStyler().setLegendPosition(Styler.LegendPosition.OutsideS);
        chart.getStyler().setLegendLayout(Styler.LegendLayout.Horizontal);
        chart.getStyler().setYAxisMin(-0.6);
        chart.getStyler().setYAxisMax(size - 0.4);
        chart.getStyler().setYAxisDecimalPattern("0");
        chart.getStyler().setMarkerSize(8);
        for (int i = 0; i < size; i++) {
            double base = centred ? i : i - 0.45;
            double[] top = new double[n];
            for (int k = 0; k < n; k++) {
                double v = trace.get(k).value(kind, i);
                top[k] = base + (Double.isNaN(v) ? 0 : scale * (centred ? v - 1.0 : v));
            }
            Plots.row(chart, kind.label() + " " + i, t, top, base, Plots.PALETTE[i % Plots.PALETTE.length], 140, 0.6f);
            chart.getSeriesMap().get(kind.label() + " " + i).setShowInLegend(false);
        }
        List<Double> rx = new ArrayList<>();
        List<Double> ry = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            if (trace.get(k).robotInView()) {
                rx.add(t[k]);
                ry.add((double) trace.get(k).robotIndex());
            }
        }
        if (!rx.isEmpty()) {
            XYSeries robot = chart.addSeries("the Braitenberg robot's direction (ground truth)   ",
                    rx.stream().mapToDouble(Double::doubleValue).toArray(),
                    ry.stream().mapToDouble(Double::doubleValue).toArray());
            robot.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            // wider than the winner's line drawn over it, so both show where they agree
            robot.setMarker(SeriesMarkers.CIRCLE);
            robot.setMarkerColor(new Color(255, 140, 0, 150));
        }
        addWinner(chart, trace, t);
        Plots.write(chart, png);
    }

    /** The winner as a step line, broken where a cycle has none. */
    private static void addWinner(XYChart chart, List<ValidationSample> trace, double[] t) {
        int[] winners = new int[trace.size()];
        for (int k = 0; k < winners.length; k++) {
            winners[k] = trace.get(k).hasWinner() ? trace.get(k).winner() : -1;
        }
        Plots.addWinnerLine(chart, winners, t, 1.4f);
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
                ValidationMetrics m = run.metrics();
                if (m.courseWinners() == 0) {
                    continue;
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

    private static final Color IOR_ON = Plots.PALETTE[0];
    private static final Color IOR_OFF = Plots.PALETTE[1];
    private static final Color LONE = new Color(70, 70, 70);
    private static final BasicStroke LONE_STROKE = new BasicStroke(1.2f);
}
