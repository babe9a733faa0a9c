package io.github.conaim.app.report;

import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.PioneerModel;
import io.github.conaim.sim.scene.Obstacle;
import io.github.conaim.sim.scene.RobotRole;
import io.github.conaim.sim.scene.RobotSpec;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.Wall;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.markers.Marker;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The built-in {@link TrajectoryRenderer}: each test run's path (x, y in metres) as a line on axes
 * with equal scales, its start as a dot, its end as a cross, or as a star where the run ended in a
 * collision; the configuration, seed and scene in the title, and a legend under the plot. Without a
 * scene it draws the paths alone; {@link SceneTrajectoryRenderer} gives it the scene to draw under
 * them.
 */
public final class XChartTrajectoryRenderer implements TrajectoryRenderer {

    /** Width of the plot panel, px; its height follows the drawn area's aspect ratio. */
    public static final int PANEL_WIDTH = 640;

    /**
     * The markers of the run ends, in a class of their own: they subclass XChart's {@code Marker},
     * and a class holding them would not link without XChart (see {@link Plots#write}).
     */
    static final class Markers {
        /** The marker of a collision: an eight-pointed star. */
        static final Marker COLLISION = new Marker() {
            @Override
            public void paint(Graphics2D g, double x, double y, int size) {
                Path2D.Double star = new Path2D.Double();
                double outer = size * 0.85;
                double inner = outer * 0.45;
                for (int i = 0; i < 16; i++) {
                    double r = i % 2 == 0 ? outer : inner;
                    double a = Math.PI * i / 8;
                    if (i == 0) {
                        star.moveTo(x + r * Math.cos(a), y + r * Math.sin(a));
                    } else {
                        star.lineTo(x + r * Math.cos(a), y + r * Math.sin(a));
                    }
                }
                star.closePath();
                g.fill(star);
                Color c = g.getColor();
                g.setColor(Color.BLACK);
                g.setStroke(new BasicStroke(0.8f));
                g.draw(star);
                g.setColor(c);
            }
        };

        /** The marker of an end without a collision: a bold cross. */
        static final Marker END = new Marker() {
            @Override
            public void paint(Graphics2D g, double x, double y, int size) {
                double h = size * 0.5;
                g.setStroke(new BasicStroke(2.4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(new java.awt.geom.Line2D.Double(x - h, y - h, x + h, y + h));
                g.draw(new java.awt.geom.Line2D.Double(x - h, y + h, x + h, y - h));
            }
        };

        private Markers() {
        }
    }

    /** Creates the renderer. */
    public XChartTrajectoryRenderer() {
        Plotting.require(); // stateless otherwise
    }

    @Override
    public void render(RunResult run, Path png) {
        draw(run, null, png);
    }

    /**
     * Draws the run's test trajectories, over {@code scene} when it is given.
     *
     * @param run   the run
     * @param scene the scene to draw under the paths, or null for plain axes
     * @param png   the file to write (and its SVG)
     */
    static void draw(RunResult run, Scene scene, Path png) {
        List<List<TimedPose>> runs = run.testTrajectories();
        double[] b = bounds(runs, scene);
        String title = run.slug() + ", seed " + run.seed() + ": test trajectories ("
                + run.configuration().experiment().scene() + " scene, " + runs.size()
                + (runs.size() == 1 ? " test run)" : " test runs)");
        // equal scales: paint once, then set the panel's height so that a metre is as tall as it is wide
        int height = (int) Math.round(PANEL_WIDTH * (b[3] - b[1]) / (b[2] - b[0]));
        XYChart chart = chart(run, scene, b, height);
        for (int iter = 0; iter < 4; iter++) {
            BufferedImage scratch = new BufferedImage(PANEL_WIDTH, height, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = scratch.createGraphics();
            try {
                chart.paint(g, PANEL_WIDTH, height);
            } finally {
                g.dispose();
            }
            double perMetreX = (chart.getScreenXFromChart(b[2]) - chart.getScreenXFromChart(b[0])) / (b[2] - b[0]);
            double plotH = chart.getScreenYFromChart(b[1]) - chart.getScreenYFromChart(b[3]);
            int change = (int) Math.round(perMetreX * (b[3] - b[1]) - plotH);
            if (change == 0) {
                break;
            }
            height += change;
            chart = chart(run, scene, b, height);
        }
        List<PanelFigure.LegendItem> legend = new ArrayList<>();
        List<PanelFigure.LegendItem> marks = new ArrayList<>();
        for (int k = 0; k < runs.size(); k++) {
            if (runs.get(k).isEmpty()) {
                continue;
            }
            EpisodeMetrics m = run.test().get(k);
            legend.add(PanelFigure.LegendItem.line(String.format(Locale.ROOT, "test run %d: %d actions, %s", k,
                    m.steps(), m.collided() ? "collided" : "no collision"), colour(k), 2f));
        }
        marks.add(PanelFigure.LegendItem.marker("start", Plots.NEUTRAL, SeriesMarkers.CIRCLE));
        marks.add(PanelFigure.LegendItem.marker("end (no collision)", Plots.NEUTRAL, Markers.END));
        marks.add(PanelFigure.LegendItem.marker("end by a collision", Plots.NEUTRAL, Markers.COLLISION));
        if (scene != null && scene.robots().stream().anyMatch(XChartTrajectoryRenderer::drawnRobot)) {
            marks.add(PanelFigure.LegendItem.band("Braitenberg robot at its start pose", robotColour(scene)));
        }
        new PanelFigure(title, List.of(chart), 1, "x, m", "y, m", List.of(legend, marks), 10).write(png);
    }

    private static Color colour(int k) {
        return Plots.PALETTE[k % Plots.PALETTE.length];
    }

    private static boolean drawnRobot(RobotSpec r) {
        return r.role() != RobotRole.ATTENTIVE && r.pose().isPresent();
    }

    private static Color robotColour(Scene scene) {
        return scene.robots().stream().filter(XChartTrajectoryRenderer::drawnRobot).map(r -> new Color(r.rgb()))
                .findFirst().orElse(Color.GRAY);
    }

    /** @return {minX, minY, maxX, maxY}: the scene's bounds (else the paths' with 10 % more), padded */
    private static double[] bounds(List<List<TimedPose>> runs, Scene scene) {
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
        for (List<TimedPose> run : runs) {
            for (TimedPose p : run) {
                b[0] = Math.min(b[0], p.pose().x());
                b[1] = Math.min(b[1], p.pose().y());
                b[2] = Math.max(b[2], p.pose().x());
                b[3] = Math.max(b[3], p.pose().y());
            }
        }
        if (scene != null) {
            double[] s = scene.bounds();
            for (int i = 0; i < 2; i++) {
                b[i] = Math.min(b[i], s[i] - 0.3);
                b[i + 2] = Math.max(b[i + 2], s[i + 2] + 0.3);
            }
            return b;
        }
        if (b[0] > b[2]) { // no poses at all: a unit square
            return new double[] {0, 0, 1, 1};
        }
        double span = Math.max(Math.max(b[2] - b[0], b[3] - b[1]) * 1.1, 0.5);
        double cx = (b[0] + b[2]) / 2;
        double cy = (b[1] + b[3]) / 2;
        return new double[] {cx - span / 2, cy - span / 2, cx + span / 2, cy + span / 2};
    }

    private static XYChart chart(RunResult run, Scene scene, double[] b, int height) {
        XYChart chart = Plots.panel("", PANEL_WIDTH, height);
        chart.getStyler().setXAxisMin(b[0]);
        chart.getStyler().setXAxisMax(b[2]);
        chart.getStyler().setYAxisMin(b[1]);
        chart.getStyler().setYAxisMax(b[3]);
        chart.getStyler().setDecimalPattern("0.#");
        chart.getStyler().setMarkerSize(10);
        if (scene != null) {
            addScene(chart, scene);
        }
        List<List<TimedPose>> runs = run.testTrajectories();
        boolean any = false;
        for (int k = 0; k < runs.size(); k++) {
            List<TimedPose> poses = runs.get(k);
            if (poses.isEmpty()) {
                continue;
            }
            any = true;
            Color c = colour(k);
            double[] x = poses.stream().mapToDouble(p -> p.pose().x()).toArray();
            double[] y = poses.stream().mapToDouble(p -> p.pose().y()).toArray();
            XYSeries path = chart.addSeries("run " + k, x, y);
            path.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
            path.setLineColor(c);
            path.setLineStyle(new BasicStroke(1.6f));
            path.setMarker(SeriesMarkers.NONE);
            point(chart, "run " + k + " start", x[0], y[0], SeriesMarkers.CIRCLE, c);
            point(chart, "run " + k + " end", x[x.length - 1], y[y.length - 1],
                    run.test().get(k).collided() ? Markers.COLLISION : Markers.END, c);
        }
        if (!any) {
            XYSeries none = chart.addSeries("no poses", new double[] {(b[0] + b[2]) / 2}, new double[] {(b[1] + b[3]) / 2});
            none.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            none.setMarker(SeriesMarkers.NONE);
        }
        return chart;
    }

    private static void point(XYChart chart, String name, double x, double y, Marker marker, Color c) {
        XYSeries s = chart.addSeries(name, new double[] {x}, new double[] {y});
        s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
        s.setMarker(marker);
        s.setMarkerColor(c);
    }

    /** Walls as thick lines, obstacles as filled outlines, other robots as boxes at their start poses. */
    private static void addScene(XYChart chart, Scene scene) {
        int n = 0;
        for (Wall w : scene.walls()) {
            XYSeries s = chart.addSeries("wall " + n++, new double[] {w.x1(), w.x2()}, new double[] {w.y1(), w.y2()});
            s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
            s.setLineColor(new Color(w.rgb()));
            s.setLineStyle(new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            s.setMarker(SeriesMarkers.NONE);
        }
        n = 0;
        for (Obstacle o : scene.obstacles()) {
            shape(chart, "object " + n++, outline(o), new Color(o.rgb()));
        }
        n = 0;
        for (RobotSpec r : scene.robots()) {
            if (drawnRobot(r)) {
                Pose p = r.pose().orElseThrow();
                double l = PioneerModel.P3DX.bodyLength() / 2;
                double w = PioneerModel.P3DX.bodyWidth() / 2;
                shape(chart, "robot " + n++, place(new double[][] {{-l, -w}, {l, -w}, {l, w}, {-l, w}}, p.x(), p.y(),
                        p.yaw()), new Color(r.rgb()));
            }
        }
    }

    private static void shape(XYChart chart, String name, double[][] pts, Color c) {
        double[] x = new double[pts.length + 1];
        double[] y = new double[pts.length + 1];
        for (int i = 0; i <= pts.length; i++) {
            x[i] = pts[i % pts.length][0];
            y[i] = pts[i % pts.length][1];
        }
        XYSeries s = chart.addSeries(name, x, y);
        s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.PolygonArea);
        s.setFillColor(Plots.translucent(c, 200));
        s.setLineColor(c.darker());
        s.setLineStyle(new BasicStroke(1.2f));
        s.setMarker(SeriesMarkers.NONE);
    }

    /** @return the obstacle's outline in world coordinates (a circle as a 48-gon) */
    static double[][] outline(Obstacle o) {
        if (o instanceof Obstacle.Cylinder c) {
            double[][] pts = new double[48][];
            for (int i = 0; i < 48; i++) {
                double a = 2 * Math.PI * i / 48;
                pts[i] = new double[] {c.x() + c.radius() * Math.cos(a), c.y() + c.radius() * Math.sin(a)};
            }
            return pts;
        }
        if (o instanceof Obstacle.Box bx) {
            double w = bx.width() / 2;
            double h = bx.height() / 2;
            return place(new double[][] {{-w, -h}, {w, -h}, {w, h}, {-w, h}}, bx.x(), bx.y(), bx.yaw());
        }
        Obstacle.Polygon p = (Obstacle.Polygon) o;
        return place(p.vertices(), p.x(), p.y(), p.yaw());
    }

    private static double[][] place(double[][] local, double x, double y, double yaw) {
        double c = Math.cos(yaw);
        double s = Math.sin(yaw);
        double[][] out = new double[local.length][];
        for (int i = 0; i < local.length; i++) {
            out[i] = new double[] {x + c * local[i][0] - s * local[i][1], y + s * local[i][0] + c * local[i][1]};
        }
        return out;
    }
}
