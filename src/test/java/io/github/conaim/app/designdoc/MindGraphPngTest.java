package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.app.report.Figures;
import io.github.conaim.core.CyclePhase;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MindGraphPngTest {

    /** 7 px per character, 15 px lines: a font-free measure so the layout tests do not depend on the machine. */
    private static final GraphLayout.TextMeasure FIXED = new GraphLayout.TextMeasure() {
        @Override
        public double width(String line) {
            return 7.0 * line.length();
        }

        @Override
        public double lineHeight() {
            return 15;
        }
    };

    @Test
    void writesAPngThatDecodesWithAPlausibleSize(@TempDir Path dir) throws IOException {
        ExperimentDesign d = ThesisDesigns.exp02();
        Path file = dir.resolve("sub/exp02.png");
        BufferedImage written = MindGraphPng.write(d.graph(), "EXP02", file);
        BufferedImage read = ImageIO.read(file.toFile());
        assertNotNull(read, "not a decodable image");
        assertEquals(written.getWidth(), read.getWidth());
        assertEquals(written.getHeight(), read.getHeight());
        // 15 codelets and 14 memories over about 18 columns, wrapped into rows: a page's shape, not a strip
        double aspect = (double) read.getWidth() / read.getHeight();
        assertTrue(aspect > 0.8 && aspect < 2.2, read.getWidth() + "×" + read.getHeight());
        assertTrue(read.getWidth() > 700 && read.getWidth() < 2000, "width " + read.getWidth());
        Path svg = Figures.svgOf(file);
        String text = Files.readString(svg);
        assertTrue(text.contains("<svg") && text.contains("width=\"" + read.getWidth() + "px\""), "the SVG beside it");
        assertTrue(text.contains(">GroundTruthCodelet</text>"), "its labels are text");
        try (Stream<Path> files = Files.list(file.getParent())) {
            assertEquals(List.of(file, svg), files.sorted().toList(), "the atomic writes leave no temporary file");
        }
    }

    @Test
    void nodesArePaintedWhereTheLayoutPutsThem() {
        MindGraph g = ThesisDesigns.exp01().graph();
        BufferedImage img = MindGraphPng.render(g, "EXP01");
        // fills: codelets light blue, memory objects light yellow, the container light orange
        int blue = 0xdbe9f6;
        int yellow = 0xfff2cc;
        int orange = 0xfce4d6;
        assertTrue(count(img, blue) > 1000, "codelet boxes");
        assertTrue(count(img, yellow) > 1000, "memory ellipses");
        assertTrue(count(img, orange) > 300, "the container");
    }

    private static int count(BufferedImage img, int rgb) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if ((img.getRGB(x, y) & 0xffffff) == rgb) {
                    n++;
                }
            }
        }
        return n;
    }

    @Test
    void layoutPutsPhasesInColumnOrderAndNothingOverlaps() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            MindGraph g = d.graph();
            GraphLayout l = GraphLayout.of(g, FIXED);
            assertEquals(g.codelets().size() + g.memories().size(), l.nodes.size(), d.id());
            // a codelet of a later phase is never left of one of an earlier phase
            for (MindGraph.Node a : g.codelets()) {
                for (MindGraph.Node b : g.codelets()) {
                    if (a.phase().compareTo(b.phase()) < 0) {
                        assertTrue(l.nodes.get(a.id()).column() < l.nodes.get(b.id()).column(), d.id() + ": " + a.id() + " / " + b.id());
                    }
                }
            }
            List<GraphLayout.Placed> all = new ArrayList<>(l.nodes.values());
            for (int i = 0; i < all.size(); i++) {
                for (int j = i + 1; j < all.size(); j++) {
                    GraphLayout.Placed a = all.get(i);
                    GraphLayout.Placed b = all.get(j);
                    boolean apart = a.x() + a.w() <= b.x() || b.x() + b.w() <= a.x()
                            || a.y() + a.h() <= b.y() || b.y() + b.h() <= a.y();
                    assertTrue(apart, d.id() + ": " + a.node().id() + " overlaps " + b.node().id());
                }
            }
            for (GraphLayout.Placed p : all) {
                assertTrue(p.x() >= 0 && p.x() + p.w() <= l.width && p.y() >= GraphLayout.TOP - 1e-9
                        && p.y() + p.h() <= l.height, d.id() + ": " + p.node().id() + " is off the canvas");
            }
        }
    }

    @Test
    void edgesRunLeftToRightExceptReadsOfThePreviousCycleAndWrapBelowTheirRow() {
        MindGraph g = ThesisDesigns.exp02().graph();
        GraphLayout l = GraphLayout.of(g, FIXED);
        assertTrue(l.rowStarts.length >= 2, "the long EXP02 graph is wrapped into rows");
        assertEquals(0, l.rowStarts[0]);
        int backward = 0;
        for (GraphLayout.Route r : l.routes) {
            List<Point2D.Double> p = r.points();
            assertEquals(p.size() - 1, r.straight().size(), r.edge().toString());
            GraphLayout.Placed from = l.nodes.get(r.edge().from());
            GraphLayout.Placed to = l.nodes.get(r.edge().to());
            if (r.feedback()) {
                backward++;
                assertTrue(to.column() < from.column(), r.edge().toString());
            } else {
                assertTrue(to.column() > from.column(), r.edge().toString());
            }
            for (int i = 0; i + 1 < p.size(); i++) {
                boolean forward = r.backward() ? p.get(i + 1).x <= p.get(i).x : p.get(i + 1).x >= p.get(i).x;
                if (!forward) {
                    // the way back runs straight and level in the lane below a row, clear of every node
                    Point2D.Double a = p.get(i);
                    Point2D.Double b = p.get(i + 1);
                    assertTrue(r.straight().get(i) && Math.abs(a.y - b.y) < 1e-9, "a route doubles back: " + r.edge());
                    for (GraphLayout.Placed n : l.nodes.values()) {
                        boolean crosses = a.y > n.y() && a.y < n.y() + n.h() && Math.max(a.x, b.x) > n.x()
                                && Math.min(a.x, b.x) < n.x() + n.w();
                        assertTrue(!crosses, r.edge() + " runs back through " + n.node().id());
                    }
                }
            }
        }
        assertEquals(1, backward, "only the attentional map is read from the previous cycle");
        // every memory sits right of every codelet that writes it
        for (MindGraph.Edge e : g.edges()) {
            if (e.kind() == MindGraph.EdgeKind.OUTPUT) {
                assertTrue(l.nodes.get(e.to()).column() > l.nodes.get(e.from()).column(), e.toString());
            }
        }
        assertEquals(List.of("SENSING", "PERCEPTION", "ATTENTION", "LEARNING", "BEHAVIOR", "MOTOR"),
                l.bands.stream().map(GraphLayout.Band::label).toList());
        for (int i = 0; i + 1 < l.bands.size(); i++) {
            GraphLayout.Band a = l.bands.get(i);
            GraphLayout.Band b = l.bands.get(i + 1);
            boolean sameRow = Math.abs(a.y0() - b.y0()) < 1e-9;
            assertTrue(sameRow ? a.x1() <= b.x0() : a.y1() <= b.y0(), "phase bands overlap: " + a + ", " + b);
        }
        // every node lies inside its phase band's rows
        for (GraphLayout.Placed n : l.nodes.values()) {
            assertTrue(l.bands.stream().anyMatch(b -> n.y() >= b.y0() && n.y() + n.h() <= b.y1())
                    || n.node().kind() != MindGraph.NodeKind.CODELET, n.node().id() + " is outside every band");
        }
    }

    @Test
    void everyThesisDesignHasAReadableAspectRatio() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            GraphLayout l = GraphLayout.of(d.graph(), FIXED);
            double aspect = l.width / l.height;
            assertTrue(aspect > 0.7 && aspect < 2.5, d.id() + ": " + l.width + " × " + l.height);
        }
    }

    @Test
    void longLabelsWrap() {
        assertEquals(List.of("Sonar Buffer", "Generator Codelet"), GraphLayout.wrap("Sonar Buffer Generator Codelet", 18));
        assertEquals(List.of("Get Sonar Codelet"), GraphLayout.wrap("Get Sonar Codelet", 18));
        assertEquals(List.of("AttentionalMapMO"), GraphLayout.wrap("AttentionalMapMO", 18));
        assertEquals(List.of("VeryLongCamelCase", "MemoryName"), GraphLayout.wrap("VeryLongCamelCaseMemoryName", 18));
    }

    @Test
    void crossingsAreCountedPairwise() {
        // links (0->1) and (1->0) cross; (0->0) and (1->1) do not
        assertEquals(1, GraphLayout.crossingsOf(List.of(new int[] {0, 1}, new int[] {1, 0})));
        assertEquals(0, GraphLayout.crossingsOf(List.of(new int[] {0, 0}, new int[] {1, 1})));
        assertEquals(3, GraphLayout.crossingsOf(List.of(new int[] {0, 2}, new int[] {1, 1}, new int[] {2, 0})));
    }

    @Test
    void aPhaseColumnHasNoCodeletOfAnotherPhase() {
        MindGraph g = ThesisDesigns.validation().graph();
        GraphLayout l = GraphLayout.of(g, FIXED);
        java.util.Map<Integer, CyclePhase> phaseOfColumn = new java.util.HashMap<>();
        for (MindGraph.Node c : g.codelets()) {
            CyclePhase prev = phaseOfColumn.put(l.nodes.get(c.id()).column(), c.phase());
            assertTrue(prev == null || prev == c.phase(), c.id());
        }
    }
}
