package io.github.conaim.app.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Stroke;
import java.awt.font.FontRenderContext;
import java.awt.font.TextLayout;
import java.awt.geom.AffineTransform;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.style.markers.Marker;

/**
 * A figure of XChart panels in a grid with shared axes (small multiples): a title over the grid,
 * one y-axis title on the left and one x-axis title under it for all panels, and one legend below,
 * clear of the data. Every panel has the same size, so panels of a row share their y scale and
 * panels of a column their x scale pixel for pixel when their ranges are set alike.
 */
final class PanelFigure {

    static final Font TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 16);
    static final Font AXIS = new Font(Font.SANS_SERIF, Font.PLAIN, 13);
    static final Font LEGEND = new Font(Font.SANS_SERIF, Font.PLAIN, 12);
    private static final FontRenderContext FRC = new FontRenderContext(new AffineTransform(), true, true);
    private static final int MARGIN = 12;
    private static final int TITLE_H = 34;
    private static final int Y_TITLE_W = 26;
    private static final int X_TITLE_H = 26;
    private static final int LEGEND_ROW_H = 22;
    private static final int SAMPLE_W = 28;

    /**
     * One entry of the legend: a sample (a filled box, a line, a marker, or a line with a marker)
     * and its text.
     *
     * @param label  the text
     * @param colour the sample's colour
     * @param stroke the line's stroke, or null for no line
     * @param fill   true for a filled box (a band)
     * @param marker the marker, or null for none
     */
    record LegendItem(String label, Color colour, Stroke stroke, boolean fill, Marker marker) {

        static LegendItem line(String label, Color colour, float width) {
            return new LegendItem(label, colour, new BasicStroke(width), false, null);
        }

        static LegendItem stroke(String label, Color colour, Stroke stroke) {
            return new LegendItem(label, colour, stroke, false, null);
        }

        static LegendItem band(String label, Color colour) {
            return new LegendItem(label, colour, null, true, null);
        }

        static LegendItem marker(String label, Color colour, Marker marker) {
            return new LegendItem(label, colour, null, false, marker);
        }
    }

    private final String title;
    private final List<XYChart> panels;
    private final int columns;
    private final int cellW;
    private final int cellH;
    private final String xTitle;
    private final String yTitle;
    private final List<List<LegendItem>> legend;
    private final int legendMarkerSize;

    /**
     * @param title   the figure's title (empty for none)
     * @param panels  the panels, row by row, each {@code cellW} × {@code cellH}
     * @param columns panels per row
     * @param xTitle  the x-axis title under the grid
     * @param yTitle  the y-axis title left of it
     * @param legend  the legend below it (empty for none)
     */
    PanelFigure(String title, List<XYChart> panels, int columns, String xTitle, String yTitle,
            List<LegendItem> legend) {
        this(title, panels, columns, xTitle, yTitle, List.of(legend), 8);
    }

    /**
     * A figure whose legend has groups of items, each group starting a row of its own.
     *
     * @param legendMarkerSize the size of the legend's markers, px
     */
    PanelFigure(String title, List<XYChart> panels, int columns, String xTitle, String yTitle,
            List<List<LegendItem>> legend, int legendMarkerSize) {
        if (panels.isEmpty() || columns < 1) {
            throw new IllegalArgumentException("a figure needs at least one panel and one column");
        }
        this.title = title;
        this.panels = List.copyOf(panels);
        this.columns = Math.min(columns, panels.size());
        this.cellW = panels.get(0).getWidth();
        this.cellH = panels.get(0).getHeight();
        this.xTitle = xTitle;
        this.yTitle = yTitle;
        this.legend = legend.stream().map(List::copyOf).toList();
        this.legendMarkerSize = legendMarkerSize;
    }

    private int rows() {
        return (panels.size() + columns - 1) / columns;
    }

    private int gridX() {
        return MARGIN + (yTitle.isEmpty() ? 0 : Y_TITLE_W);
    }

    private int gridY() {
        return title.isEmpty() ? MARGIN : TITLE_H;
    }

    int width() {
        return gridX() + columns * cellW + MARGIN;
    }

    int height() {
        return gridY() + rows() * cellH + (xTitle.isEmpty() ? 0 : X_TITLE_H) + legendRows().size() * LEGEND_ROW_H
                + MARGIN;
    }

    /** The legend's items broken into rows that fit the figure's width. */
    private List<List<LegendItem>> legendRows() {
        List<List<LegendItem>> rows = new ArrayList<>();
        double room = width() - 2.0 * MARGIN;
        for (List<LegendItem> group : legend) {
            double used = 0;
            List<LegendItem> row = new ArrayList<>();
            for (LegendItem it : group) {
                double w = itemWidth(it);
                if (!row.isEmpty() && used + w > room) {
                    rows.add(row);
                    row = new ArrayList<>();
                    used = 0;
                }
                row.add(it);
                used += w;
            }
            if (!row.isEmpty()) {
                rows.add(row);
            }
        }
        return rows;
    }

    private static double itemWidth(LegendItem it) {
        return SAMPLE_W + 6 + textWidth(it.label(), LEGEND) + 22;
    }

    /** Writes the figure as PNG and SVG. */
    void write(Path png) {
        Figures.write(png, width(), height(), this::paint);
    }

    void paint(Graphics2D g) {
        int gx = gridX();
        int gy = gridY();
        if (!title.isEmpty()) {
            text(g, title, TITLE, width() / 2.0, 23, 0.5);
        }
        // the state is saved and restored by hand: VectorGraphics2D's SVG does not undo a
        // create()d graphics' transform on dispose()
        AffineTransform base = g.getTransform();
        for (int i = 0; i < panels.size(); i++) {
            int x = gx + (i % columns) * cellW;
            int y = gy + (i / columns) * cellH;
            g.translate(x, y);
            g.setClip(new Rectangle2D.Double(0, 0, cellW, cellH));
            panels.get(i).paint(g, cellW, cellH);
            g.setClip(null);
            g.setTransform(base);
        }
        int bottom = gy + rows() * cellH;
        if (!yTitle.isEmpty()) {
            g.translate(MARGIN + 15, gy + rows() * cellH / 2.0);
            g.rotate(-Math.PI / 2);
            text(g, yTitle, AXIS, 0, 0, 0.5);
            g.setTransform(base);
        }
        if (!xTitle.isEmpty()) {
            text(g, xTitle, AXIS, gx + columns * cellW / 2.0, bottom + 18, 0.5);
            bottom += X_TITLE_H;
        }
        for (List<LegendItem> row : legendRows()) {
            double w = row.stream().mapToDouble(PanelFigure::itemWidth).sum() - 22;
            double x = (width() - w) / 2;
            double cy = bottom + LEGEND_ROW_H / 2.0;
            for (LegendItem it : row) {
                sample(g, it, x, cy);
                text(g, it.label(), LEGEND, x + SAMPLE_W + 6, cy + 4.5, 0);
                x += itemWidth(it);
            }
            bottom += LEGEND_ROW_H;
        }
    }

    private void sample(Graphics2D g, LegendItem it, double x, double cy) {
        g.setColor(it.colour());
        if (it.fill()) {
            g.fill(new Rectangle2D.Double(x, cy - 6, SAMPLE_W, 12));
        }
        if (it.stroke() != null) {
            g.setStroke(it.stroke());
            g.draw(new Line2D.Double(x, cy, x + SAMPLE_W, cy));
        }
        if (it.marker() != null) {
            g.setStroke(new BasicStroke(1.5f));
            it.marker().paint(g, x + SAMPLE_W / 2.0, cy, legendMarkerSize);
        }
    }

    /** @return the advance of {@code s} in {@code font}, px */
    static double textWidth(String s, Font font) {
        return s.isEmpty() ? 0 : new TextLayout(s, font, FRC).getAdvance();
    }

    /**
     * Draws {@code s} in black as text (the SVG keeps it as text, in the font's family with generic
     * fallbacks); {@code align} 0 puts x at the text's left end, 0.5 at its centre.
     */
    static void text(Graphics2D g, String s, Font font, double x, double baseline, double align) {
        if (s.isEmpty()) {
            return;
        }
        Color before = g.getColor();
        Font was = g.getFont();
        g.setColor(Color.BLACK);
        g.setFont(font);
        g.drawString(s, (float) (x - align * textWidth(s, font)), (float) baseline);
        g.setColor(before);
        g.setFont(was);
    }
}
