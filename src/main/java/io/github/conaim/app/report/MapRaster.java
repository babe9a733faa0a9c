package io.github.conaim.app.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.nio.file.Path;
import java.util.Locale;

/**
 * A map of n directions over time as a raster: time left to right in strips of
 * {@link #STRIP_S} s stacked top to bottom, one row per index (0 at the top), each cell coloured
 * by the map's value, the winner of each cycle marked by a black bar through the middle of its row,
 * and optionally a second index (a ground truth) by an orange line along the top of its row. A
 * colour bar gives the scale. Written as PNG and SVG ({@link Figures#write}).
 */
final class MapRaster {

    /** Seconds of the run in one strip. */
    static final double STRIP_S = 30;
    private static final int ROW_H = 13;
    private static final int PX_PER_S = 36;
    private static final int LEFT = 64;
    private static final int STRIP_GAP = 34;

    private MapRaster() {
    }

    /** Value i of sample k's map. */
    @FunctionalInterface
    interface Values {
        double at(int k, int i);
    }

    /**
     * The samples to draw, in time order, evenly spaced.
     *
     * @param samples the number of samples, at least 1
     * @param size    the number of directions (rows)
     * @param tMs     simulated time of sample k, ms
     * @param value   value i of sample k's map, NaN if absent
     * @param winner  the winner's index at sample k, or −1
     * @param marked  the marked index at sample k (a ground truth), or −1
     */
    record Trace(int samples, int size, java.util.function.IntToLongFunction tMs, Values value,
            java.util.function.IntUnaryOperator winner, java.util.function.IntUnaryOperator marked) {
        long tMs(int k) {
            return tMs.applyAsLong(k);
        }

        double value(int k, int i) {
            return value.at(k, i);
        }

        int winner(int k) {
            return winner.applyAsInt(k);
        }

        int marked(int k) {
            return marked.applyAsInt(k);
        }
    }

    /**
     * How the values are coloured and labelled.
     *
     * @param centred    a diverging scale around 1 (blue below, red above); otherwise from white at 0
     *                   to dark at the largest value (values below 0 drawn as 0)
     * @param what       the map's name, for the colour bar
     * @param markLabel  what {@link Trace#marked} is, for the legend; null when nothing is marked
     * @param maxSeconds the most seconds drawn from the start of the trace (the rest is left out and
     *                   the subtitle says so)
     */
    record Style(boolean centred, String what, String markLabel, double maxSeconds) {
    }

    /** Draws {@code trace}; the callers have checked that plotting is available. */
    static void draw(String title, Trace trace, Style style, Path png) {
        if (trace.samples() < 1) {
            throw new IllegalArgumentException("a map plot needs at least one sample");
        }
        int size = trace.size();
        boolean centred = style.centred();
        long step = trace.samples() > 1 ? Math.max(1, trace.tMs(1) - trace.tMs(0)) : 100;
        double fullS = (trace.tMs(trace.samples() - 1) + step) / 1000.0;
        double endS = Math.min(fullS, style.maxSeconds());
        int n = 0;
        while (n < trace.samples() && trace.tMs(n) / 1000.0 < endS - 1e-9) {
            n++;
        }
        n = Math.max(1, n);
        // the scale: the attentional map from its lowest value through 1 to its highest, each side on
        // its own extent; the salience map from 0 to its highest
        double lowest = 1;
        double highest = centred ? 1 : 0;
        for (int k = 0; k < n; k++) {
            for (int i = 0; i < size; i++) {
                double v = trace.value(k, i);
                if (!Double.isNaN(v)) {
                    lowest = Math.min(lowest, v);
                    highest = Math.max(highest, v);
                }
            }
        }
        double below = 1 - lowest > 1e-12 ? 1 - lowest : 1;
        double above = centred ? (highest - 1 > 1e-12 ? highest - 1 : 1) : (highest > 0 ? highest : 1);
        int strips = Math.max(1, (int) Math.ceil(endS / STRIP_S - 1e-9));
        double stripS = STRIP_S; // a shorter run leaves the rest of its strip blank, so every figure reads alike
        int plotW = (int) Math.ceil(stripS * PX_PER_S);
        int stripH = size * ROW_H;
        int top = 58;
        int width = LEFT + plotW + 30;
        int legendTop = top + strips * (stripH + STRIP_GAP) + 6;
        int height = legendTop + 64;
        int shown = n;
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
                    + " time runs left to right, " + fmt(stripS) + " s per strip"
                    + (fullS > endS + 1e-9 ? "; the first " + fmt(endS) + " s of " + fmt(fullS) + " s" : ""), 16, 40);
            for (int st = 0; st < strips; st++) {
                int y0 = top + st * (stripH + STRIP_GAP);
                double t0 = st * stripS;
                drawStrip(g, trace, style, shown, y0, t0, stripS, step, plotW, below, above);
            }
            drawLegend(g, style, plotW, legendTop, below, above);
        });
    }

    /** Draws one strip of a map raster: the cells, the winner and mark bars, the frame and the axes. */
    private static void drawStrip(java.awt.Graphics2D g, Trace trace, Style style, int shown, int y0, double t0,
            double stripS, long step, int plotW, double below, double above) {
        int size = trace.size();
        int stripH = size * ROW_H;
        boolean centred = style.centred();
        for (int k = 0; k < shown; k++) {
            double ts = trace.tMs(k) / 1000.0;
            if (ts < t0 - 1e-9 || ts >= t0 + stripS - 1e-9) {
                continue;
            }
            double x = LEFT + (ts - t0) * PX_PER_S;
            double w = step / 1000.0 * PX_PER_S;
            for (int i = 0; i < size; i++) {
                double v = trace.value(k, i);
                g.setColor(Double.isNaN(v) ? MISSING : centred
                        ? diverging(v < 1 ? (v - 1.0) / below : (v - 1.0) / above) : sequential(v / above));
                g.fill(new Rectangle2D.Double(x, y0 + i * ROW_H, w + 0.02, ROW_H));
            }
        }
        // the marks, each run of cycles with the same index as one bar
        for (int mark = style.markLabel() == null ? 1 : 0; mark < 2; mark++) {
            boolean robot = mark == 0;
            int runIndex = -1;
            double runStart = 0;
            double runEnd = 0;
            for (int k = 0; k <= shown; k++) {
                boolean present = k < shown;
                double ts = present ? trace.tMs(k) / 1000.0 : Double.NaN;
                boolean inStrip = present && ts >= t0 - 1e-9 && ts < t0 + stripS - 1e-9;
                int index = !inStrip ? -1 : robot ? trace.marked(k) : trace.winner(k);
                double x = inStrip ? LEFT + (ts - t0) * PX_PER_S : 0;
                if (index >= 0 && index == runIndex && Math.abs(x - runEnd) < 1e-6) {
                    runEnd = x + step / 1000.0 * PX_PER_S;
                    continue;
                }
                if (runIndex >= 0) {
                    g.setColor(robot ? MARK : Color.BLACK);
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

    /** Draws a map raster's time axis title, colour bar and marks legend. */
    private static void drawLegend(java.awt.Graphics2D g, Style style, int plotW, int legendTop, double below,
            double above) {
        boolean centred = style.centred();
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
        String scaleText = style.what() + (centred ? " (blue inhibited, red excited)" : "");
        g.drawString(scaleText, bx + bw + 10, by + 10);
        int mx = bx + bw + 20 + sm.stringWidth(scaleText);
        g.setColor(Color.BLACK);
        g.fill(new Rectangle2D.Double(mx, by + 4, 22, 4));
        g.setColor(INK);
        g.drawString("winner", mx + 28, by + 10);
        if (style.markLabel() != null) {
            int rx = mx + 40 + sm.stringWidth("winner");
            g.setColor(MARK);
            g.fill(new Rectangle2D.Double(rx, by + 4, 22, 2.5));
            g.setColor(INK);
            g.drawString(style.markLabel(), rx + 28, by + 10);
        }
    }

    static String fmt(double v) {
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
    private static final Color MARK = new Color(255, 140, 0);
    private static final java.awt.Font TITLE_FONT = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.BOLD, 15);
    private static final java.awt.Font TEXT_FONT = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 12);
    private static final java.awt.Font SMALL_FONT = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 11);
}
