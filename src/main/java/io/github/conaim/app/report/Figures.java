package io.github.conaim.app.report;

import de.erichseifert.vectorgraphics2d.VectorGraphics2D;
import de.erichseifert.vectorgraphics2d.svg.SVGProcessor;
import de.erichseifert.vectorgraphics2d.util.PageSize;
import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.Overlay;
import io.github.conaim.sim.WorldRenderer;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Consumer;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.knowm.xchart.internal.chartpart.Chart;

/**
 * Writes every figure twice: a PNG for the web and, beside it, an SVG of the same drawing for print
 * ({@code x.png} and {@code x.svg}). Both come from one painter, a raster {@link Graphics2D} for the
 * PNG and VectorGraphics2D (XChart's dependency) for the SVG; each file is written atomically, the
 * PNG first. The SVG's clip ids are numbered in order, so the same drawing gives the same bytes;
 * its numbers are rounded to 1/10 px and the segments of a polyline joined into one path, which
 * keeps the files of long traces small. Text drawn as text gets generic fallbacks for its font
 * family; XChart draws its own labels as glyph outlines.
 */
public final class Figures {

    private static final Pattern CLIP_ID = Pattern.compile("clip-?\\d+");
    private static final Pattern LONG_NUMBER = Pattern.compile("(?<!opacity:)-?\\d+\\.\\d{2,}");
    /** A text element; group 2 is its content. */
    private static final Pattern TEXT = Pattern.compile("(<text[^>]*>)([^<]*)(</text>)");
    /** The font family of a text element, to which generic fallbacks are added. */
    private static final Pattern FONT_FAMILY = Pattern.compile("font-family:(&quot;[^&;]*&quot;|[^;\"]*);");
    /** A line element as VectorGraphics2D writes it, with the whitespace before it. */
    private static final Pattern LINE = Pattern.compile("(\\s*)<line style=\"([^\"]*)\" x1=\"([^\"]*)\" x2=\"([^\"]*)\""
            + " y1=\"([^\"]*)\" y2=\"([^\"]*)\"/>");

    private Figures() {
    }

    /** @return the SVG beside {@code png}: its name with {@code .svg} for {@code .png} */
    public static Path svgOf(Path png) {
        String name = png.getFileName().toString();
        String stem = name.endsWith(".png") ? name.substring(0, name.length() - 4) : name;
        return png.resolveSibling(stem + ".svg");
    }

    /**
     * Paints a figure into {@code png} and {@link #svgOf its SVG}.
     *
     * @param png     the PNG to write; the SVG goes beside it
     * @param width   the figure's width, px
     * @param height  its height, px
     * @param painter draws the figure from (0, 0) on a white background, anti-aliased
     */
    public static void write(Path png, int width, int height, Consumer<Graphics2D> painter) {
        AtomicFiles.writeBytes(png, png(width, height, painter));
        AtomicFiles.writeBytes(svgOf(png), svg(width, height, painter));
    }

    /** Writes an XChart chart as PNG and SVG. */
    static void write(Chart<?, ?> chart, Path png) {
        write(png, chart.getWidth(), chart.getHeight(), g -> chart.paint(g, chart.getWidth(), chart.getHeight()));
    }

    /**
     * Writes the current state of a world as PNG and SVG, drawn by the sim package's renderer.
     *
     * @param renderer its renderer
     * @param world    the world
     * @param overlay  what to draw over it
     * @param png      the PNG; the SVG goes beside it
     */
    public static void writeWorld(WorldRenderer renderer, PioneerWorld world, Overlay overlay, Path png) {
        WorldRenderer.writePng(renderer.render(world, overlay), png);
        AtomicFiles.writeBytes(svgOf(png), svg(renderer.width(), renderer.height(),
                g -> renderer.paint(g, world, overlay)));
    }

    /** @return the PNG bytes of the figure */
    static byte[] png(int width, int height, Consumer<Graphics2D> painter) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            prepare(g, width, height);
            painter.accept(g);
        } finally {
            g.dispose();
        }
        return encodePng(image);
    }

    /** @return {@code image} encoded as PNG */
    static byte[] encodePng(BufferedImage image) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            if (!ImageIO.write(image, "png", out)) {
                throw new IllegalStateException("no PNG writer in this Java runtime");
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot encode a PNG: " + e.getMessage(), e);
        }
        return out.toByteArray();
    }

    /** @return the SVG bytes of the figure */
    static byte[] svg(int width, int height, Consumer<Graphics2D> painter) {
        VectorGraphics2D g = new VectorGraphics2D();
        try {
            prepare(g, width, height);
            painter.accept(g);
        } finally {
            g.dispose();
        }
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            new SVGProcessor().getDocument(g.getCommands(), new PageSize(0.0, 0.0, width, height)).writeTo(out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot encode an SVG: " + e.getMessage(), e);
        }
        String text = FONT_FAMILY.matcher(out.toString(StandardCharsets.UTF_8)).replaceAll(
                "font-family:$1,Helvetica,Arial,sans-serif;");
        return compact(stableIds(text)).getBytes(StandardCharsets.UTF_8);
    }

    /**
     * Shrinks an SVG without changing the drawing: numbers rounded to 1/10 px (opacities and text
     * kept), and each run of {@code <line>} elements of one style that continue each other (XChart
     * draws a polyline one segment at a time) joined into one {@code <path>}.
     */
    static String compact(String svg) {
        StringBuilder rounded = new StringBuilder(svg.length());
        Matcher t = TEXT.matcher(svg);
        int from = 0;
        while (t.find()) { // the words and numbers of a text element stay as they are
            roundNumbers(svg.substring(from, t.start(2)), rounded);
            rounded.append(t.group(2));
            from = t.end(2);
        }
        roundNumbers(svg.substring(from), rounded);
        Matcher m = LINE.matcher(rounded);
        StringBuilder out = new StringBuilder(rounded.length());
        int at = 0;
        String style = null;
        String endX = null;
        String endY = null;
        StringBuilder path = null;
        while (m.find()) {
            boolean continues = path != null && m.start() == at && m.group(2).equals(style)
                    && m.group(3).equals(endX) && m.group(5).equals(endY);
            if (continues) {
                path.append(" L").append(m.group(4)).append(',').append(m.group(6));
            } else {
                if (path != null) {
                    out.append(path).append("\"/>");
                }
                out.append(rounded, at, m.start()).append(m.group(1));
                style = m.group(2);
                path = new StringBuilder("<path style=\"").append(style).append("\" d=\"M").append(m.group(3))
                        .append(',').append(m.group(5)).append(" L").append(m.group(4)).append(',').append(m.group(6));
            }
            endX = m.group(4);
            endY = m.group(6);
            at = m.end();
        }
        if (path != null) {
            out.append(path).append("\"/>");
        }
        out.append(rounded, at, rounded.length());
        return out.toString();
    }

    private static void roundNumbers(String part, StringBuilder out) {
        Matcher n = LONG_NUMBER.matcher(part);
        while (n.find()) {
            n.appendReplacement(out, round(n.group()));
        }
        n.appendTail(out);
    }

    private static String round(String number) {
        String r = new java.math.BigDecimal(number).setScale(1, java.math.RoundingMode.HALF_EVEN).stripTrailingZeros()
                .toPlainString();
        return r.equals("-0") ? "0" : r;
    }

    /**
     * Renames the clip paths {@code clip1, clip2, ...} in order of appearance: VectorGraphics2D names
     * them after the clip shape's hash code, which for a general path differs from run to run.
     */
    static String stableIds(String svg) {
        Map<String, String> names = new LinkedHashMap<>();
        Matcher m = CLIP_ID.matcher(svg);
        StringBuilder out = new StringBuilder(svg.length());
        while (m.find()) {
            String name = names.computeIfAbsent(m.group(), k -> "clip" + (names.size() + 1));
            m.appendReplacement(out, name);
        }
        m.appendTail(out);
        return out.toString();
    }

    private static void prepare(Graphics2D g, int width, int height) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, width, height);
    }
}
