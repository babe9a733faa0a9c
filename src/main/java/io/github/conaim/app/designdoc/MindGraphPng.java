package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import io.github.conaim.app.report.Figures;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;

/**
 * Draws a {@link MindGraph} as a PNG, and the same drawing as an SVG beside it, with Java2D alone
 * (no Graphviz): the {@link GraphLayout} that Eclipse ELK makes, one shaded cluster per cycle
 * phase, codelets as boxes, memory objects as rounded boxes, memory containers as double
 * octagons; orthogonal wires, reads grey, writes blue, reads of the previous cycle's value dashed
 * red, broadcasts dotted, a dot where wires sharing a port split; a title and a legend.
 */
public final class MindGraphPng {

    private static final Font LABEL = new Font(Font.SANS_SERIF, Font.PLAIN, 12);
    private static final Font TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 15);
    private static final Font PHASE = new Font(Font.SANS_SERIF, Font.BOLD, 11);
    private static final Color INPUT = new Color(0x59, 0x59, 0x59);
    private static final Color OUTPUT = new Color(0x2f, 0x55, 0x97);
    private static final Color FEEDBACK = new Color(0xc0, 0x50, 0x4d);
    private static final Color CODELET_FILL = new Color(0xdb, 0xe9, 0xf6);
    private static final Color MEMORY_FILL = new Color(0xff, 0xf2, 0xcc);
    private static final Color CONTAINER_FILL = new Color(0xfc, 0xe4, 0xd6);
    private static final Color BORDER = new Color(0x33, 0x33, 0x33);
    private static final Color[] BANDS = {new Color(0xf3, 0xf6, 0xfa), new Color(0xf7, 0xf7, 0xf2)};
    private static final Color BAND_EDGE = new Color(0xd0, 0xd4, 0xda);
    private static final double LEGEND_H = 40;

    private MindGraphPng() {
    }

    /**
     * @param graph the graph
     * @param title the title drawn at the top; may be empty
     * @return the image
     */
    public static BufferedImage render(MindGraph graph, String title) {
        Elk.require();
        Drawing d = new Drawing(graph, title);
        BufferedImage img = new BufferedImage(d.width, d.height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            d.paint(g);
        } finally {
            g.dispose();
        }
        return img;
    }

    /**
     * Renders and writes a PNG and, beside it, an SVG of the same drawing ({@link Figures#svgOf}),
     * each atomically (temporary file, then rename).
     *
     * @param graph  the graph
     * @param title  the title
     * @param target the PNG
     * @return the image written
     */
    public static BufferedImage write(MindGraph graph, String title, Path target) {
        Elk.require();
        io.github.conaim.app.report.Plotting.require(); // the SVG is drawn by XChart's VectorGraphics2D
        Drawing d = new Drawing(graph, title);
        BufferedImage img = render(graph, title);
        Figures.write(target, d.width, d.height, d::paint);
        return img;
    }

    /** The laid-out graph and its size. */
    private static final class Drawing {
        final GraphLayout layout;
        final String title;
        final int width;
        final int height;

        Drawing(MindGraph graph, String title) {
            FontMetrics fm = metrics(LABEL);
            this.layout = GraphLayout.of(graph, new GraphLayout.TextMeasure() {
                @Override
                public double width(String line) {
                    return fm.stringWidth(line);
                }

                @Override
                public double lineHeight() {
                    return fm.getHeight();
                }
            });
            this.title = title;
            int titleW = metrics(TITLE).stringWidth(title) + (int) (2 * GraphLayout.MARGIN);
            this.width = (int) Math.ceil(Math.max(Math.max(layout.width, titleW), legendWidth()));
            this.height = (int) Math.ceil(layout.height + LEGEND_H);
        }

        void paint(Graphics2D g) {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            drawBands(g, layout);
            g.setFont(TITLE);
            g.setColor(BORDER);
            g.drawString(title, (float) GraphLayout.MARGIN, 22f);
            for (GraphLayout.Route r : layout.routes) {
                drawRoute(g, r);
            }
            g.setColor(INPUT);
            for (Point2D.Double j : layout.junctions) {
                g.fill(new Ellipse2D.Double(j.x - 2.5, j.y - 2.5, 5, 5));
            }
            for (GraphLayout.Placed p : layout.nodes.values()) {
                drawNode(g, p);
            }
            drawLegend(g, layout.height + 6);
        }
    }

    private static FontMetrics metrics(Font f) {
        BufferedImage scratch = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = scratch.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            return g.getFontMetrics(f);
        } finally {
            g.dispose();
        }
    }

    private static void drawBands(Graphics2D g, GraphLayout layout) {
        g.setFont(PHASE);
        FontMetrics fm = g.getFontMetrics();
        int i = 0;
        for (GraphLayout.Band b : layout.bands) {
            Shape band = new Rectangle2D.Double(b.x0(), b.y0(), b.x1() - b.x0(), b.y1() - b.y0());
            g.setColor(BANDS[i++ % BANDS.length]);
            g.fill(band);
            g.setColor(BAND_EDGE);
            g.setStroke(new BasicStroke(1f));
            g.draw(band);
            g.setColor(new Color(0x77, 0x77, 0x77));
            g.drawString(b.label(), (float) (b.x0() + 8), (float) (b.y0() + 4 + fm.getAscent()));
        }
    }

    private static void drawRoute(Graphics2D g, GraphLayout.Route r) {
        Color c = r.feedback() ? FEEDBACK : r.edge().kind() == MindGraph.EdgeKind.INPUT ? INPUT : OUTPUT;
        float[] dash = r.feedback() ? new float[] {6f, 4f}
                : r.edge().kind() == MindGraph.EdgeKind.BROADCAST ? new float[] {2f, 3f} : null;
        g.setColor(c);
        g.setStroke(new BasicStroke(1.3f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, dash, 0f));
        List<Point2D.Double> pts = r.points();
        Point2D.Double end = pts.get(pts.size() - 1);
        Point2D.Double before = pts.get(pts.size() - 2);
        double len = Math.max(1e-9, before.distance(end));
        double ux = (end.x - before.x) / len;
        double uy = (end.y - before.y) / len;
        // the line stops at the arrow's base, so that the tip stays sharp
        double cut = Math.min(7, len);
        Path2D.Double path = new Path2D.Double();
        path.moveTo(pts.get(0).x, pts.get(0).y);
        for (int i = 1; i < pts.size() - 1; i++) {
            path.lineTo(pts.get(i).x, pts.get(i).y);
        }
        path.lineTo(end.x - ux * cut, end.y - uy * cut);
        g.draw(path);
        arrow(g, end, ux, uy);
    }

    /** A filled arrow head with its tip at {@code tip}, pointing along the unit vector (ux, uy). */
    private static void arrow(Graphics2D g, Point2D.Double tip, double ux, double uy) {
        Path2D.Double p = new Path2D.Double();
        p.moveTo(tip.x, tip.y);
        p.lineTo(tip.x - 8 * ux - 3.5 * uy, tip.y - 8 * uy + 3.5 * ux);
        p.lineTo(tip.x - 8 * ux + 3.5 * uy, tip.y - 8 * uy - 3.5 * ux);
        p.closePath();
        g.setStroke(new BasicStroke(1f));
        g.fill(p);
    }

    private static void drawNode(Graphics2D g, GraphLayout.Placed p) {
        g.setStroke(new BasicStroke(1.2f));
        switch (p.node().kind()) {
            case CODELET -> {
                Shape s = new Rectangle2D.Double(p.x(), p.y(), p.w(), p.h());
                fillAndDraw(g, s, CODELET_FILL);
            }
            case MEMORY_OBJECT -> fillAndDraw(g, new RoundRectangle2D.Double(p.x(), p.y(), p.w(), p.h(), 14, 14),
                    MEMORY_FILL);
            case MEMORY_CONTAINER -> {
                fillAndDraw(g, octagon(p.x(), p.y(), p.w(), p.h()), CONTAINER_FILL);
                g.setColor(BORDER);
                g.draw(octagon(p.x() + 4, p.y() + 4, p.w() - 8, p.h() - 8));
            }
        }
        g.setFont(LABEL);
        g.setColor(Color.BLACK);
        FontMetrics fm = g.getFontMetrics();
        double lineH = fm.getHeight();
        double top = p.cy() - p.lines().size() * lineH / 2 + fm.getAscent();
        for (int i = 0; i < p.lines().size(); i++) {
            String line = p.lines().get(i);
            g.drawString(line, (float) (p.cx() - fm.stringWidth(line) / 2.0), (float) (top + i * lineH));
        }
    }

    private static void fillAndDraw(Graphics2D g, Shape s, Color fill) {
        g.setColor(fill);
        g.fill(s);
        g.setColor(BORDER);
        g.draw(s);
    }

    private static Shape octagon(double x, double y, double w, double h) {
        double cx = Math.min(12, w / 4);
        double cy = Math.min(10, h / 3);
        Path2D.Double o = new Path2D.Double();
        o.moveTo(x + cx, y);
        o.lineTo(x + w - cx, y);
        o.lineTo(x + w, y + cy);
        o.lineTo(x + w, y + h - cy);
        o.lineTo(x + w - cx, y + h);
        o.lineTo(x + cx, y + h);
        o.lineTo(x, y + h - cy);
        o.lineTo(x, y + cy);
        o.closePath();
        return o;
    }

    /** @return the width the legend needs, its margins included */
    private static int legendWidth() {
        BufferedImage scratch = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = scratch.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            return (int) Math.ceil(drawLegend(g, 0) - 22 + GraphLayout.MARGIN);
        } finally {
            g.dispose();
        }
    }

    /** @return the x where the legend ends */
    private static double drawLegend(Graphics2D g, double y) {
        g.setFont(LABEL);
        FontMetrics fm = g.getFontMetrics();
        double x = GraphLayout.MARGIN;
        double cy = y + 14;
        g.setStroke(new BasicStroke(1.2f));
        fillAndDraw(g, new Rectangle2D.Double(x, cy - 8, 26, 16), CODELET_FILL);
        x = legendText(g, fm, "codelet", x + 32, cy);
        fillAndDraw(g, new RoundRectangle2D.Double(x, cy - 8, 30, 16, 10, 10), MEMORY_FILL);
        x = legendText(g, fm, "memory object", x + 36, cy);
        fillAndDraw(g, octagon(x, cy - 9, 32, 18), CONTAINER_FILL);
        x = legendText(g, fm, "memory container", x + 38, cy);
        x = legendLine(g, fm, x, cy, INPUT, null, "reads");
        x = legendLine(g, fm, x, cy, OUTPUT, null, "writes");
        return legendLine(g, fm, x, cy, FEEDBACK, new float[] {6f, 4f}, "reads the previous cycle's value");
    }

    private static double legendLine(Graphics2D g, FontMetrics fm, double x, double cy, Color c, float[] dash,
            String text) {
        g.setColor(c);
        g.setStroke(new BasicStroke(1.3f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 10f, dash, 0f));
        g.draw(new Line2D.Double(x, cy, x + 28, cy));
        arrow(g, new Point2D.Double(x + 34, cy), 1, 0);
        return legendText(g, fm, text, x + 40, cy);
    }

    private static double legendText(Graphics2D g, FontMetrics fm, String text, double x, double cy) {
        g.setColor(Color.BLACK);
        g.drawString(text, (float) x, (float) (cy + fm.getAscent() / 2.0 - 1));
        return x + fm.stringWidth(text) + 22;
    }

}
