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
 * attentional course around winners. Same style as {@link Plots}; files are written atomically.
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
        chart.getStyler().setMarkerSize(4);
        for (int i = 0; i < size; i++) {
            double base = centred ? i : i - 0.45;
            double[] px = new double[2 * n];
            double[] py = new double[2 * n];
            for (int k = 0; k < n; k++) {
                double v = trace.get(k).value(kind, i);
                double h = Double.isNaN(v) ? 0 : scale * (centred ? v - 1.0 : v);
                px[k] = t[k];
                py[k] = base + h;
                px[2 * n - 1 - k] = t[k];
                py[2 * n - 1 - k] = base;
            }
            Color c = Plots.PALETTE[i % Plots.PALETTE.length];
            XYSeries row = chart.addSeries(kind.label() + " " + i, px, py);
            row.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.PolygonArea);
            row.setFillColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 140));
            row.setLineColor(c);
            row.setLineStyle(new BasicStroke(0.6f));
            row.setMarker(SeriesMarkers.NONE);
            row.setShowInLegend(false);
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
            XYSeries robot = chart.addSeries("Braitenberg robot (ground truth)",
                    rx.stream().mapToDouble(Double::doubleValue).toArray(),
                    ry.stream().mapToDouble(Double::doubleValue).toArray());
            robot.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            robot.setMarker(SeriesMarkers.CIRCLE);
            robot.setMarkerColor(new Color(90, 90, 90, 110));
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
     * time since it fired; with SPEC §5's course of a lone winner, 1 + δ(Δ), for comparison, and
     * the same mean of every other run given (e.g. the IOR-off control, flat at 1).
     *
     * @param title the chart's title
     * @param runs  the runs to draw, labelled by their settings
     * @param ior   the course parameters of the lone-winner reference
     * @param png   the file to write
     */
    public static void course(String title, List<ValidationExperiment.Result> runs, IorParameters ior, Path png) {
        Plotting.require();
        if (runs.isEmpty()) {
            throw new IllegalArgumentException("a course plot needs at least one run");
        }
        XYChart chart = new XYChartBuilder().width(WIDTH).height(COURSE_HEIGHT).title(title)
                .xAxisTitle("time since the winner fired, s").yAxisTitle("attentional map M at the winner's index").build();
        Plots.style(chart.getStyler());
        chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNE);
        chart.getStyler().setXAxisDecimalPattern("0.#");
        chart.getStyler().setXAxisTickMarkSpacingHint(70);
        ExponentialInhibitionOfReturn reference = new ExponentialInhibitionOfReturn(ior);
        // the lone winner at 10 ms steps plus its exact peaks; the uneven union of x values also
        // keeps XChart from putting a tick at every 100 ms sample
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
        for (double d : at) {
            x[p] = d / 1000.0;
            y[p] = 1.0 + amplitude(reference, ior, d);
            p++;
        }
        XYSeries lone = chart.addSeries("a lone winner (SPEC §5)", x, y);
        lone.setLineColor(new Color(150, 150, 150));
        lone.setLineStyle(new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {6f, 4f}, 0f));
        lone.setMarker(SeriesMarkers.NONE);
        for (int r = 0; r < runs.size(); r++) {
            ValidationExperiment.Result run = runs.get(r);
            ValidationMetrics m = run.metrics();
            double[] mean = m.courseMean();
            double[] rx = new double[mean.length];
            for (int j = 0; j < mean.length; j++) {
                rx[j] = j * m.periodMs() / 1000.0;
            }
            if (m.courseWinners() == 0) {
                continue;
            }
            XYSeries s = chart.addSeries(String.format(Locale.ROOT, "%s, IOR %s: mean of %d winners",
                    run.settings().score(), run.settings().ior() ? "on" : "off", m.courseWinners()), rx, mean);
            s.setLineColor(Plots.PALETTE[r % Plots.PALETTE.length]);
            s.setLineStyle(new BasicStroke(2f));
            s.setMarker(SeriesMarkers.NONE);
        }
        Plots.write(chart, png);
    }
}
