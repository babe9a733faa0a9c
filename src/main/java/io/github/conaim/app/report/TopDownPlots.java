package io.github.conaim.app.report;

import io.github.conaim.attention.Winner;
import io.github.conaim.experiment.validation.TopDownValidation;
import io.github.conaim.robot.SonarHeadings;
import java.awt.BasicStroke;
import java.awt.Color;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The figures of the top-down validation ({@link TopDownValidation}), in the style of
 * {@link ValidationPlots}: panels with shared axes and one legend below ({@link PanelFigure}),
 * each written as PNG and SVG.
 */
public final class TopDownPlots {

    private static final Color GOAL = Plots.PALETTE[4];
    private static final Color WINNER = Plots.PALETTE[0];
    private static final Color ENDOGENOUS = Plots.PALETTE[0];
    private static final Color AT_GOAL = Plots.PALETTE[4];
    private static final Color AT_STIMULUS = Plots.PALETTE[1];
    private static final Color MARGIN = new Color(70, 70, 70);
    private static final BasicStroke GOAL_STROKE = new BasicStroke(7f);
    private static final BasicStroke WINNER_STROKE = new BasicStroke(1.8f);
    private static final BasicStroke MARGIN_STROKE = new BasicStroke(1.2f);
    /** Wide and under the ENDOGENOUS line, so that both show where they coincide. */
    private static final BasicStroke AT_GOAL_STROKE = new BasicStroke(6f);

    private TopDownPlots() {
    }

    /**
     * The winner's direction against the goal's over time in the no-stimulus runs: one panel per
     * run (IOR on, the no-IOR control), the goal as a wide orange band, the winner as a blue line.
     *
     * @param title the figure's title
     * @param v     the measurements
     * @param png   the file to write (and its SVG beside it)
     */
    public static void goal(String title, TopDownValidation v, Path png) {
        Plotting.require();
        List<XYChart> panels = new ArrayList<>();
        double end = 0;
        for (TopDownValidation.GoalRun run : v.goalRuns()) {
            List<TopDownValidation.Cycle> cs = run.cycles();
            end = Math.max(end, (cs.get(cs.size() - 1).timeMs() + 100) / 1000.0);
        }
        for (TopDownValidation.GoalRun run : v.goalRuns()) {
            List<TopDownValidation.Cycle> cs = run.cycles();
            String name = String.format(Locale.ROOT, "%s: winner at the goal in %d of %d cycles (%.1f%%)",
                    run.ior() ? "IOR on (SPEC §5)" : "IOR off (control)", run.atGoal(), cs.size(),
                    100.0 * run.atGoal() / cs.size());
            XYChart chart = Plots.panel(name, 960, 250);
            chart.getStyler().setXAxisMin(0.0);
            chart.getStyler().setXAxisMax(end);
            chart.getStyler().setYAxisMin(-0.5);
            chart.getStyler().setYAxisMax(7.5);
            chart.getStyler().setYAxisDecimalPattern("0");
            chart.getStyler().setXAxisDecimalPattern("0");
            chart.getStyler().setYAxisTickMarkSpacingHint(18);
            double[][] g = steps(cs, true);
            XYSeries gs = chart.addSeries("goal", g[0], g[1]);
            gs.setLineColor(Plots.translucent(GOAL, 150));
            gs.setLineStyle(GOAL_STROKE);
            gs.setMarker(SeriesMarkers.NONE);
            double[][] w = steps(cs, false);
            XYSeries ws = chart.addSeries("winner", w[0], w[1]);
            ws.setLineColor(WINNER);
            ws.setLineStyle(WINNER_STROKE);
            ws.setMarker(SeriesMarkers.NONE);
            for (Winner.Origin o : Winner.Origin.values()) {
                List<double[]> at = new ArrayList<>();
                for (TopDownValidation.Cycle c : cs) {
                    if (c.recorded() == o) {
                        at.add(new double[] {c.timeMs() / 1000.0, c.winner()});
                    }
                }
                if (at.isEmpty()) {
                    continue;
                }
                XYSeries m = chart.addSeries(o.name(), at.stream().mapToDouble(a -> a[0]).toArray(),
                        at.stream().mapToDouble(a -> a[1]).toArray());
                m.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
                m.setMarker(o == Winner.Origin.ENDOGENOUS ? SeriesMarkers.CIRCLE : SeriesMarkers.DIAMOND);
                m.setMarkerColor(o == Winner.Origin.ENDOGENOUS ? WINNER : AT_STIMULUS);
            }
            panels.add(chart);
        }
        List<PanelFigure.LegendItem> legend = List.of(
                new PanelFigure.LegendItem("goal direction (the top-down map's 1)", Plots.translucent(GOAL, 150),
                        GOAL_STROKE, false, null),
                PanelFigure.LegendItem.line("winner direction", WINNER, 1.8f),
                PanelFigure.LegendItem.marker("winner recorded, caused by the goal (ENDOGENOUS)", WINNER,
                        SeriesMarkers.CIRCLE),
                PanelFigure.LegendItem.marker("winner recorded, bottom-up (EXOGENOUS)", AT_STIMULUS,
                        SeriesMarkers.DIAMOND));
        new PanelFigure(title, panels, 1, "time, s", "direction, sonar index (" + headings() + ")",
                List.of(legend), 7).write(png);
    }

    /** The goal or the winner as a step line over the cycles; a cycle without a winner breaks the line. */
    private static double[][] steps(List<TopDownValidation.Cycle> cs, boolean goal) {
        List<double[]> pts = new ArrayList<>();
        for (TopDownValidation.Cycle c : cs) {
            int y = goal ? c.goal() : c.winner();
            double t = c.timeMs() / 1000.0;
            double y0 = y < 0 ? Double.NaN : y;
            pts.add(new double[] {t, y0});
            pts.add(new double[] {t + 0.1, y0});
        }
        double[] x = new double[pts.size()];
        double[] y = new double[pts.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = pts.get(i)[0];
            y[i] = pts.get(i)[1];
        }
        return new double[][] {x, y};
    }

    private static String headings() {
        double[] deg = SonarHeadings.degrees();
        return String.format(Locale.ROOT, "0 = %.0f° left, %d = %.0f° right", deg[0], deg.length - 1,
                deg[deg.length - 1]);
    }

    /**
     * Who wins against the top-down weight with a salient stimulus present: three panels (the
     * fixed readings without IOR, with IOR, and the validation scene with IOR), each with the
     * share of the recorded winners the goal caused (ENDOGENOUS) and the share of the cycles whose
     * winner is the goal (and, on the fixed readings, the stimulus), against the weight; the fixed
     * readings' analytic margin as a thin vertical line.
     *
     * @param title the figure's title
     * @param v     the measurements
     * @param png   the file to write (and its SVG beside it)
     */
    public static void weight(String title, TopDownValidation v, Path png) {
        Plotting.require();
        List<XYChart> panels = new ArrayList<>();
        panels.add(sweep(String.format(Locale.ROOT, "fixed readings, IOR off (%.0f s each)",
                TopDownValidation.FIXED_RUN_MS / 1000.0), v.fixedSweep(false), true));
        panels.add(sweep(String.format(Locale.ROOT, "fixed readings, IOR on (%.0f s each)",
                TopDownValidation.FIXED_RUN_MS / 1000.0), v.fixedSweep(true), true));
        panels.add(sweep(String.format(Locale.ROOT, "%s scene, IOR on (%.0f s each)", v.sceneName(),
                v.sceneSeconds()), v.sceneSweep(), false));
        List<PanelFigure.LegendItem> legend = List.of(
                new PanelFigure.LegendItem("recorded winners caused by the goal (ENDOGENOUS)", ENDOGENOUS,
                        new BasicStroke(2.2f), false, SeriesMarkers.CIRCLE),
                PanelFigure.LegendItem.stroke("cycles with the winner at the goal", Plots.translucent(AT_GOAL, 170),
                        AT_GOAL_STROKE),
                PanelFigure.LegendItem.line("cycles with the winner at the stimulus (fixed readings)", AT_STIMULUS,
                        1.6f),
                PanelFigure.LegendItem.stroke(String.format(Locale.ROOT,
                        "the stimulus's margin, w = 178/180 = %.3f (fixed readings)", TopDownValidation.MARGIN),
                        MARGIN, MARGIN_STROKE));
        new PanelFigure(title, panels, 3, "top-down weight w (the stimulus's and F1, F2's weights are 1)",
                "share, %", List.of(legend), 6).write(png);
    }

    private static XYChart sweep(String name, List<TopDownValidation.Point> points, boolean fixed) {
        XYChart chart = Plots.panel(name, 400, 330);
        chart.getStyler().setXAxisMin(0.0);
        chart.getStyler().setXAxisMax(3.0);
        // a hair beyond 0 and 100: XChart puts only those two ticks on a panel whose data are all 0 or 100
        chart.getStyler().setYAxisMin(-1e-6);
        chart.getStyler().setYAxisMax(100 + 1e-6);
        chart.getStyler().setXAxisDecimalPattern("0.#");
        chart.getStyler().setYAxisDecimalPattern("0");
        chart.getStyler().setYAxisTickMarkSpacingHint(40);
        int n = points.size();
        double[] x = new double[n];
        double[] endo = new double[n];
        double[] goal = new double[n];
        double[] stim = new double[n];
        for (int i = 0; i < n; i++) {
            TopDownValidation.Point p = points.get(i);
            x[i] = p.weight();
            endo[i] = 100 * p.endogenousShare();
            goal[i] = 100 * p.atGoalShare();
            stim[i] = 100.0 * p.atStimulus() / p.cycles();
        }
        if (fixed) {
            XYSeries m = chart.addSeries("margin", new double[] {TopDownValidation.MARGIN, TopDownValidation.MARGIN},
                    new double[] {0, 100});
            m.setLineColor(MARGIN);
            m.setLineStyle(MARGIN_STROKE);
            m.setMarker(SeriesMarkers.NONE);
            XYSeries s = chart.addSeries("at the stimulus", x, stim);
            s.setLineColor(AT_STIMULUS);
            s.setLineStyle(new BasicStroke(1.6f));
            s.setMarker(SeriesMarkers.NONE);
        }
        XYSeries g = chart.addSeries("at the goal", x, goal);
        g.setLineColor(Plots.translucent(AT_GOAL, 170));
        g.setLineStyle(AT_GOAL_STROKE);
        g.setMarker(SeriesMarkers.NONE);
        XYSeries e = chart.addSeries("endogenous", x, endo);
        e.setLineColor(ENDOGENOUS);
        e.setMarkerColor(ENDOGENOUS);
        e.setLineStyle(new BasicStroke(2.2f));
        e.setMarker(SeriesMarkers.CIRCLE);
        return chart;
    }
}
