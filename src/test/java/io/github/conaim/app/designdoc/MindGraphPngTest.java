package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.app.report.Figures;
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
        // 15 codelets and 14 memories, phases stacked top to bottom: a page's shape, not a strip
        double aspect = (double) read.getWidth() / read.getHeight();
        assertTrue(aspect > 0.7 && aspect < 2.2, read.getWidth() + "×" + read.getHeight());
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
    void phasesAreStackedInCycleOrderAndNothingOverlaps() {
        for (ExperimentDesign d : designs()) {
            MindGraph g = d.graph();
            GraphLayout l = GraphLayout.of(g, FIXED);
            assertEquals(g.codelets().size() + g.memories().size(), l.nodes.size(), d.id());
            // each phase's cluster lies below the one before it, and holds its nodes
            for (int i = 0; i + 1 < l.bands.size(); i++) {
                assertTrue(l.bands.get(i).y1() <= l.bands.get(i + 1).y0(), d.id() + ": " + l.bands.get(i));
            }
            for (MindGraph.Node c : g.codelets()) {
                GraphLayout.Placed p = l.nodes.get(c.id());
                assertEquals(MindGraphDot.phaseName(c.phase()), l.bands.get(p.band()).label(), d.id() + ": " + c.id());
            }
            for (GraphLayout.Placed p : l.nodes.values()) {
                GraphLayout.Band b = l.bands.get(p.band());
                assertTrue(p.x() >= b.x0() && p.x() + p.w() <= b.x1() && p.y() >= b.y0() && p.y() + p.h() <= b.y1(),
                        d.id() + ": " + p.node().id() + " is outside its band " + b);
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
    void everyWireIsOrthogonalRunsFromItsSourceToItsTargetAndPassesThroughNoNode() {
        for (ExperimentDesign d : designs()) {
            MindGraph g = d.graph();
            GraphLayout l = GraphLayout.of(g, FIXED);
            assertEquals(g.edges().size(), l.routes.size(), d.id());
            int feedback = 0;
            for (GraphLayout.Route r : l.routes) {
                List<Point2D.Double> p = r.points();
                GraphLayout.Placed from = l.nodes.get(r.edge().from());
                GraphLayout.Placed to = l.nodes.get(r.edge().to());
                assertTrue(onBorder(p.get(0), from), d.id() + ": " + r.edge() + " starts off " + from.node().id());
                assertTrue(onBorder(p.get(p.size() - 1), to), d.id() + ": " + r.edge() + " ends off " + to.node().id());
                for (int i = 0; i + 1 < p.size(); i++) {
                    Point2D.Double a = p.get(i);
                    Point2D.Double b = p.get(i + 1);
                    assertTrue(Math.abs(a.x - b.x) < 1e-6 || Math.abs(a.y - b.y) < 1e-6,
                            d.id() + ": " + r.edge() + " has a slanted segment " + a + " " + b);
                    for (GraphLayout.Placed n : l.nodes.values()) {
                        boolean crosses = Math.max(a.x, b.x) > n.x() + 0.5 && Math.min(a.x, b.x) < n.x() + n.w() - 0.5
                                && Math.max(a.y, b.y) > n.y() + 0.5 && Math.min(a.y, b.y) < n.y() + n.h() - 0.5;
                        assertTrue(!crosses, d.id() + ": " + r.edge() + " runs through " + n.node().id());
                    }
                }
                feedback += r.feedback() ? 1 : 0;
            }
            if (d.id().equals("EXP02")) {
                assertEquals(1, feedback, "only the attentional map is read from the previous cycle");
            }
        }
    }

    @Test
    void theSameGraphGivesTheSameLayout() {
        MindGraph g = ThesisDesigns.exp02().graph();
        GraphLayout a = GraphLayout.of(g, FIXED);
        GraphLayout b = GraphLayout.of(g, FIXED);
        assertEquals(a.nodes, b.nodes);
        assertEquals(a.routes, b.routes);
        assertEquals(a.bands, b.bands);
    }

    @Test
    void everyThesisDesignHasAReadableAspectRatio() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            GraphLayout l = GraphLayout.of(d.graph(), FIXED);
            double aspect = l.width / l.height;
            assertTrue(aspect > 0.6 && aspect < 3.5, d.id() + ": " + l.width + " × " + l.height);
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
    void theTouchLearnerReadsTheSalienceMapAndMemoriesAreNamedAlike() {
        MindGraph g = PiagetDesigns.touch().graph();
        assertEquals(List.of("SALIENCE_MAP"), g.inputsOf("Learner"));
        GraphLayout l = GraphLayout.of(g, FIXED);
        assertTrue(l.routes.stream().anyMatch(r -> r.edge().to().equals("Learner")), "the Learner's input is drawn");
        for (ExperimentDesign d : designs()) {
            for (MindGraph.Node m : d.graph().memories()) {
                if (!m.name().equals("WheelsContainer")) {
                    assertTrue(m.name().matches("[A-Z][A-Z0-9_]*"), d.id() + ": memory " + m.name()
                            + " is not named as the others (UPPER_SNAKE)");
                }
            }
        }
    }

    @Test
    void withoutElkTheDrawingSaysWhatIsMissing() throws IOException {
        assertTrue(Elk.available());
        try (java.net.URLClassLoader bare = new java.net.URLClassLoader(new java.net.URL[0], null)) {
            assertTrue(!Elk.present(bare), "a class loader without ELK");
        }
        assertTrue(Elk.MISSING.contains("org.eclipse.elk:org.eclipse.elk.alg.layered"));
    }

    private static List<ExperimentDesign> designs() {
        List<ExperimentDesign> out = new ArrayList<>(ThesisDesigns.all());
        out.addAll(PiagetDesigns.all());
        return out;
    }

    /** Whether a point lies on the border of a node's box (ports are on the sides). */
    private static boolean onBorder(Point2D.Double p, GraphLayout.Placed n) {
        double e = 1.0;
        boolean inX = p.x >= n.x() - e && p.x <= n.x() + n.w() + e;
        boolean inY = p.y >= n.y() - e && p.y <= n.y() + n.h() + e;
        boolean side = Math.abs(p.x - n.x()) < e || Math.abs(p.x - n.x() - n.w()) < e
                || Math.abs(p.y - n.y()) < e || Math.abs(p.y - n.y() - n.h()) < e;
        return inX && inY && side;
    }
}
