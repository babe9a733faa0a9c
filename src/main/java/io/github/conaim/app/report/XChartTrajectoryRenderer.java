package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import io.github.conaim.experiment.TimedPose;
import java.awt.BasicStroke;
import java.awt.Color;
import java.nio.file.Path;
import java.util.List;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The fallback {@link TrajectoryRenderer}: each test run's path (x, y) as a line over plain axes
 * with equal scales, its start as a circle and its end as a cross. It knows nothing of the scene
 * but its name; a renderer from the world package draws the walls and objects too.
 */
public final class XChartTrajectoryRenderer implements TrajectoryRenderer {

    /** Width of the image, px; it is 10 px taller, which leaves a square plot area. */
    public static final int SIZE = 700;

    /** Creates the renderer. */
    public XChartTrajectoryRenderer() {
        Plotting.require(); // stateless otherwise
    }

    @Override
    public void render(String sceneName, List<List<TimedPose>> runs, Path png) {
        double minX = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (List<TimedPose> run : runs) {
            for (TimedPose p : run) {
                minX = Math.min(minX, p.pose().x());
                maxX = Math.max(maxX, p.pose().x());
                minY = Math.min(minY, p.pose().y());
                maxY = Math.max(maxY, p.pose().y());
            }
        }
        if (minX > maxX) { // no poses at all: an empty unit square
            minX = 0;
            maxX = 1;
            minY = 0;
            maxY = 1;
        }
        // equal scales: both axes span the larger extent (+10 %), centred on the data
        double span = Math.max(Math.max(maxX - minX, maxY - minY) * 1.1, 0.5);
        double cx = (minX + maxX) / 2;
        double cy = (minY + maxY) / 2;

        XYChart chart = new XYChartBuilder().width(SIZE).height(SIZE + 10).title("Test trajectories, "
                + sceneName + " scene (" + runs.size() + (runs.size() == 1 ? " run)" : " runs)"))
                .xAxisTitle("x, m   (circle: start, cross: end)").yAxisTitle("y, m").build();
        Plots.style(chart.getStyler());
        chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideNE);
        chart.getStyler().setLegendBackgroundColor(new Color(255, 255, 255, 220));
        chart.getStyler().setXAxisMin(cx - span / 2);
        chart.getStyler().setXAxisMax(cx + span / 2);
        chart.getStyler().setYAxisMin(cy - span / 2);
        chart.getStyler().setYAxisMax(cy + span / 2);
        chart.getStyler().setDecimalPattern("0.0");
        boolean any = false;
        for (int k = 0; k < runs.size(); k++) {
            List<TimedPose> run = runs.get(k);
            if (run.isEmpty()) {
                continue;
            }
            any = true;
            Color c = Plots.PALETTE[k % Plots.PALETTE.length];
            double[] x = run.stream().mapToDouble(p -> p.pose().x()).toArray();
            double[] y = run.stream().mapToDouble(p -> p.pose().y()).toArray();
            XYSeries path = chart.addSeries("run " + k + " (" + run.size() + " poses)", x, y);
            path.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
            path.setLineColor(c);
            path.setLineStyle(new BasicStroke(1.5f));
            path.setMarker(SeriesMarkers.NONE);
            XYSeries start = chart.addSeries("run " + k + " start", new double[] {x[0]}, new double[] {y[0]});
            start.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            start.setMarker(SeriesMarkers.CIRCLE);
            start.setMarkerColor(c);
            start.setShowInLegend(false);
            XYSeries end = chart.addSeries("run " + k + " end", new double[] {x[x.length - 1]},
                    new double[] {y[y.length - 1]});
            end.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            end.setMarker(SeriesMarkers.CROSS);
            end.setMarkerColor(c);
            end.setShowInLegend(false);
        }
        if (!any) {
            XYSeries none = chart.addSeries("no poses", new double[] {cx}, new double[] {cy});
            none.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            none.setMarker(SeriesMarkers.NONE);
        }
        chart.getStyler().setMarkerSize(9);
        Plots.write(chart, png);
    }
}
