package io.github.conaim.app.report;

import io.github.conaim.experiment.stats.Statistics;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * A dot-and-interval plot of main effects (a forest plot), drawn with Java2D: one panel per
 * configuration, side by side on one shared effect axis; one row per factor, labelled with the
 * factor and both its levels ("learner: STANDARD → CST"), the rows sorted by the largest effect
 * any configuration shows; each effect a point with its 95% interval as a bar, filled when the
 * interval excludes 0. A factor a configuration does not read is a grey "not read" band, never a
 * point at 0; an effect that cannot be estimated says "undefined".
 */
public final class EffectPlot {

    /** A factor: its name and its two levels, first and second. */
    public record Factor(String name, String first, String second) {
        /** @return "name: first → second" */
        public String label() {
            return name + ": " + first + " → " + second;
        }
    }

    /** What one configuration shows for one factor. */
    public sealed interface Cell permits Effect, NotRead, Undefined {
    }

    /** An estimated effect with its interval. */
    public record Effect(Statistics.Estimate estimate) implements Cell {
        public Effect {
            Objects.requireNonNull(estimate, "estimate");
        }
    }

    /** The configuration's agent does not read what the factor changes. */
    public record NotRead() implements Cell {
    }

    /** No estimate: too few settings on one side. */
    public record Undefined() implements Cell {
    }

    private static final Font TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 15);
    private static final Font TEXT = new Font(Font.SANS_SERIF, Font.PLAIN, 12);
    private static final Font SMALL = new Font(Font.SANS_SERIF, Font.PLAIN, 11);
    private static final Font HEAD = new Font(Font.SANS_SERIF, Font.BOLD, 12);
    private static final Color INK = new Color(0x22, 0x22, 0x22);
    private static final Color GRID = new Color(0xe4, 0xe4, 0xe4);
    private static final Color ZERO = new Color(0x88, 0x88, 0x88);
    private static final Color SIGNIFICANT = new Color(0x1f, 0x4e, 0x9a);
    private static final Color PLAIN = new Color(0x6b, 0x7a, 0x90);
    private static final Color NOT_READ = new Color(0xf0, 0xf0, 0xf0);
    private static final int ROW = 26;
    private static final int PANEL = 230;
    private static final int GAP = 14;
    private static final int MARGIN = 20;

    private EffectPlot() {
    }

    /**
     * Draws the plot into {@code png} and the SVG beside it.
     *
     * @param png     the PNG
     * @param title   the title, e.g. "Main effects on reward per test run"
     * @param axis    the effect axis's name in words with its unit
     * @param factors the factors, in the order of {@code cells}' inner lists
     * @param panels  the configurations' names
     * @param cells   per panel, per factor
     */
    public static void write(Path png, String title, String axis, List<Factor> factors, List<String> panels,
            List<List<Cell>> cells) {
        Plotting.require();
        Layout l = new Layout(title, axis, factors, panels, cells);
        Figures.write(png, l.width, l.height, l::paint);
    }

    /** @return the row order: the largest |effect| over the panels first, factors without one last */
    static List<Integer> order(List<Factor> factors, List<List<Cell>> cells) {
        List<Integer> idx = new ArrayList<>();
        for (int i = 0; i < factors.size(); i++) {
            idx.add(i);
        }
        idx.sort(Comparator.comparingDouble((Integer i) -> -largest(cells, i)).thenComparing(i -> i));
        return idx;
    }

    private static double largest(List<List<Cell>> cells, int factor) {
        double m = -1;
        for (List<Cell> panel : cells) {
            if (panel.get(factor) instanceof Effect e && Double.isFinite(e.estimate().value())) {
                m = Math.max(m, Math.abs(e.estimate().value()));
            }
        }
        return m;
    }

    /** @return round tick values covering [lo, hi] */
    static double[] ticks(double lo, double hi) {
        double span = hi - lo;
        double raw = span / 4;
        double mag = Math.pow(10, Math.floor(Math.log10(raw)));
        double step = mag;
        for (double m : new double[] {1, 2, 2.5, 5, 10}) {
            if (m * mag >= raw) {
                step = m * mag;
                break;
            }
        }
        List<Double> t = new ArrayList<>();
        for (double v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
            t.add(Math.abs(v) < step * 1e-9 ? 0.0 : v);
        }
        return t.stream().mapToDouble(Double::doubleValue).toArray();
    }

    static String tick(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e7) {
            return String.format(Locale.ROOT, "%d", (long) v);
        }
        String s = String.format(Locale.ROOT, "%.3g", v);
        return s.contains(".") && !s.contains("e") ? s.replaceAll("0+$", "").replaceAll("\\.$", "") : s;
    }

    private static final class Layout {
        final String title;
        final String axis;
        final List<Factor> factors;
        final List<String> panels;
        final List<List<Cell>> cells;
        final List<Integer> rows;
        final int labelW;
        final int width;
        final int height;
        final double lo;
        final double hi;
        final int top;

        Layout(String title, String axis, List<Factor> factors, List<String> panels, List<List<Cell>> cells) {
            this.title = title;
            this.axis = axis;
            this.factors = factors;
            this.panels = panels;
            this.cells = cells;
            this.rows = order(factors, cells);
            FontMetrics fm = metrics(TEXT);
            int w = 0;
            for (Factor f : factors) {
                w = Math.max(w, fm.stringWidth(f.label()));
            }
            labelW = w + 12;
            double a = 0;
            double b = 0;
            for (List<Cell> p : cells) {
                for (Cell c : p) {
                    if (c instanceof Effect e && Double.isFinite(e.estimate().value())) {
                        Statistics.Estimate s = e.estimate();
                        a = Math.min(a, Double.isFinite(s.low()) ? s.low() : s.value());
                        b = Math.max(b, Double.isFinite(s.high()) ? s.high() : s.value());
                    }
                }
            }
            if (b - a < 1e-12) {
                a -= 1;
                b += 1;
            }
            double pad = (b - a) * 0.06;
            double[] t = ticks(a - pad, b + pad);
            lo = Math.min(a - pad, t[0]);
            hi = Math.max(b + pad, t[t.length - 1]);
            top = 78;
            int titleW = metrics(TITLE).stringWidth(title) + 2 * MARGIN;
            width = Math.max(MARGIN + labelW + panels.size() * (PANEL + GAP) - GAP + MARGIN, titleW);
            height = top + factors.size() * ROW + 70;
        }

        double x(int panel, double v) {
            double x0 = MARGIN + labelW + panel * (PANEL + GAP);
            return x0 + 8 + (v - lo) / (hi - lo) * (PANEL - 16);
        }

        void paint(Graphics2D g) {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            g.setColor(INK);
            g.setFont(TITLE);
            g.drawString(title, MARGIN, 24);
            g.setFont(SMALL);
            g.setColor(ZERO);
            g.drawString("Each factor: mean over the settings at its second level minus the mean at its first;"
                    + " bars: 95% Welch interval; filled: the interval excludes 0.", MARGIN, 42);
            int plotTop = top;
            int plotBottom = top + factors.size() * ROW;
            double[] t = ticks(lo, hi);
            for (int p = 0; p < panels.size(); p++) {
                double x0 = MARGIN + labelW + p * (PANEL + GAP);
                g.setFont(HEAD);
                g.setColor(INK);
                FontMetrics hm = g.getFontMetrics();
                g.drawString(panels.get(p), (float) (x0 + PANEL / 2.0 - hm.stringWidth(panels.get(p)) / 2.0), plotTop - 10);
                g.setStroke(new BasicStroke(1f));
                for (double v : t) {
                    g.setColor(v == 0 ? ZERO : GRID);
                    g.draw(new Line2D.Double(x(p, v), plotTop, x(p, v), plotBottom));
                }
                g.setColor(ZERO);
                g.draw(new Rectangle2D.Double(x0, plotTop, PANEL, plotBottom - plotTop));
                g.setFont(SMALL);
                FontMetrics sm = g.getFontMetrics();
                for (double v : t) {
                    String s = tick(v);
                    g.setColor(INK);
                    g.draw(new Line2D.Double(x(p, v), plotBottom, x(p, v), plotBottom + 4));
                    g.drawString(s, (float) (x(p, v) - sm.stringWidth(s) / 2.0), plotBottom + 16);
                }
            }
            for (int r = 0; r < rows.size(); r++) {
                int f = rows.get(r);
                double cy = plotTop + r * ROW + ROW / 2.0;
                g.setFont(TEXT);
                g.setColor(INK);
                FontMetrics fm = g.getFontMetrics();
                String label = factors.get(f).label();
                g.drawString(label, (float) (MARGIN + labelW - 10 - fm.stringWidth(label)), (float) (cy + fm.getAscent() / 2.0 - 2));
                for (int p = 0; p < panels.size(); p++) {
                    drawCell(g, p, cy, cells.get(p).get(f));
                }
            }
            g.setFont(TEXT);
            g.setColor(INK);
            FontMetrics fm = g.getFontMetrics();
            double mid = MARGIN + labelW + (panels.size() * (PANEL + GAP) - GAP) / 2.0;
            g.drawString(axis, (float) (mid - fm.stringWidth(axis) / 2.0), plotBottom + 36);
            g.setFont(SMALL);
            g.setColor(ZERO);
            g.fill(new Rectangle2D.Double(MARGIN, plotBottom + 48, 22, 12));
            g.setColor(NOT_READ);
            g.fill(new Rectangle2D.Double(MARGIN + 1, plotBottom + 49, 20, 10));
            g.setColor(INK);
            g.drawString("not read: the configuration's agent does not use what the factor changes (no effect"
                    + " to estimate, not an effect of 0)", MARGIN + 28, plotBottom + 58);
        }

        void drawCell(Graphics2D g, int p, double cy, Cell cell) {
            double x0 = MARGIN + labelW + p * (PANEL + GAP);
            g.setFont(SMALL);
            FontMetrics sm = g.getFontMetrics();
            if (cell instanceof NotRead) {
                g.setColor(NOT_READ);
                g.fill(new Rectangle2D.Double(x0 + 1, cy - ROW / 2.0 + 2, PANEL - 2, ROW - 4));
                g.setColor(ZERO);
                String s = "not read";
                g.drawString(s, (float) (x0 + PANEL / 2.0 - sm.stringWidth(s) / 2.0), (float) (cy + sm.getAscent() / 2.0 - 1));
                return;
            }
            Statistics.Estimate e = cell instanceof Effect ef ? ef.estimate() : null;
            if (e == null || !Double.isFinite(e.value())) {
                g.setColor(ZERO);
                String s = "undefined (too few settings)";
                g.drawString(s, (float) (x0 + PANEL / 2.0 - sm.stringWidth(s) / 2.0), (float) (cy + sm.getAscent() / 2.0 - 1));
                return;
            }
            boolean sig = e.low() > 0 || e.high() < 0;
            Color c = sig ? SIGNIFICANT : PLAIN;
            g.setColor(c);
            g.setStroke(new BasicStroke(1.6f));
            if (Double.isFinite(e.low()) && Double.isFinite(e.high())) {
                g.draw(new Line2D.Double(x(p, e.low()), cy, x(p, e.high()), cy));
                g.draw(new Line2D.Double(x(p, e.low()), cy - 4, x(p, e.low()), cy + 4));
                g.draw(new Line2D.Double(x(p, e.high()), cy - 4, x(p, e.high()), cy + 4));
            }
            Ellipse2D.Double dot = new Ellipse2D.Double(x(p, e.value()) - 4, cy - 4, 8, 8);
            if (sig) {
                g.fill(dot);
            } else {
                g.setColor(Color.WHITE);
                g.fill(dot);
                g.setColor(c);
                g.draw(dot);
            }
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
}
