package io.github.conaim.app.designdoc;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.piaget.design.MindGraph;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.eclipse.elk.alg.layered.LayeredLayoutProvider;
import org.eclipse.elk.alg.layered.options.CycleBreakingStrategy;
import org.eclipse.elk.alg.layered.options.LayeredOptions;
import org.eclipse.elk.alg.layered.options.NodePlacementStrategy;
import org.eclipse.elk.core.data.LayoutMetaDataService;
import org.eclipse.elk.core.math.ElkPadding;
import org.eclipse.elk.core.math.KVector;
import org.eclipse.elk.core.math.KVectorChain;
import org.eclipse.elk.core.options.CoreOptions;
import org.eclipse.elk.core.options.Direction;
import org.eclipse.elk.core.options.EdgeRouting;
import org.eclipse.elk.core.options.PortConstraints;
import org.eclipse.elk.core.options.PortSide;
import org.eclipse.elk.core.util.BasicProgressMonitor;
import org.eclipse.elk.graph.ElkBendPoint;
import org.eclipse.elk.graph.ElkEdge;
import org.eclipse.elk.graph.ElkEdgeSection;
import org.eclipse.elk.graph.ElkNode;
import org.eclipse.elk.graph.ElkPort;
import org.eclipse.elk.graph.util.ElkGraphUtil;

/**
 * The layout of a {@link MindGraph} for {@link MindGraphPng}, made by Eclipse ELK's layered
 * algorithm with orthogonal edge routing and ports, in two passes:
 * <ol>
 * <li>each cycle phase is a cluster, laid out left to right: its codelets, and the memories whose
 *     first writer is one of them (a memory nobody writes sits with its first reader). A memory
 *     has one port out, shared by all its readers, and one port in, shared by its writers; a
 *     codelet one port per memory it reads or writes. A wire leaving the cluster leaves through a
 *     port on its right side (one per source port), a wire entering it comes in through a port on
 *     its left side (one per source port);</li>
 * <li>the clusters, with those ports fixed, are laid out top to bottom, and the wires between them
 *     routed around the clusters they pass.</li>
 * </ol>
 * Each edge of the graph is then one orthogonal polyline: its piece inside the source cluster, the
 * piece between the clusters, its piece inside the target cluster. Reads of the previous cycle's
 * value are laid out as feedback edges (ELK's cycle breaking by model order: the nodes are given in
 * stepped order). Measured with a {@link TextMeasure}, so that the geometry does not depend on the
 * fonts of the machine; the same graph always gives the same layout (ELK's random seed is fixed).
 */
final class GraphLayout {

    /** Measures label text. */
    interface TextMeasure {
        /** @return the width of one line of text, px */
        double width(String line);

        /** @return the height of one line, px */
        double lineHeight();
    }

    /** A laid-out node, in absolute coordinates; {@code band} is the index of its phase band. */
    record Placed(MindGraph.Node node, int band, double x, double y, double w, double h, List<String> lines) {
        double cx() {
            return x + w / 2;
        }

        double cy() {
            return y + h / 2;
        }
    }

    /** A laid-out edge: an orthogonal polyline from the source node's side to the target node's side. */
    record Route(MindGraph.Edge edge, List<Point2D.Double> points, boolean feedback) {
    }

    /** A cycle phase's cluster. */
    record Band(String label, double x0, double x1, double y0, double y1) {
    }

    static final double MARGIN = 24;
    /** Room for the title above the drawing. */
    static final double TOP = 36;
    static final int WRAP = 18;            // characters per label line
    static final double PAD_X = 10;
    static final double PAD_Y = 7;
    /** Room for a band's label inside its top edge. */
    static final double BAND_LABEL = 22;

    final Map<String, Placed> nodes = new LinkedHashMap<>();
    final List<Route> routes = new ArrayList<>();
    final List<Band> bands = new ArrayList<>();
    /** Where wires sharing a port split, as ELK reports them. */
    final List<Point2D.Double> junctions = new ArrayList<>();
    double width;
    double height;

    static {
        // registers ELK's options (and the copy functions of their types) before any layout
        LayoutMetaDataService.getInstance();
    }

    private GraphLayout() {
    }

    static GraphLayout of(MindGraph g, TextMeasure measure) {
        GraphLayout l = new GraphLayout();
        l.build(g, measure);
        return l;
    }

    /** One phase's cluster during the layout. */
    private static final class Cluster {
        final String label;
        final ElkNode root = ElkGraphUtil.createGraph();
        final ElkNode node = ElkGraphUtil.createNode(root);
        /** Cluster ports by the id of the source port they carry, out (lower side) and in (upper side). */
        final Map<ElkPort, ElkPort> out = new LinkedHashMap<>();
        final Map<ElkPort, ElkPort> in = new LinkedHashMap<>();
        ElkNode top;       // its node in the second pass
        double x;
        double y;

        Cluster(String label) {
            this.label = label;
        }
    }

    /** The pieces of one edge: ELK edges, each in its cluster (or null for the top level). */
    private record Piece(ElkEdge edge, Cluster cluster) {
    }

    private void build(MindGraph g, TextMeasure measure) {
        // the clusters: phases in cycle order
        Map<CyclePhase, Cluster> byPhase = new LinkedHashMap<>();
        List<Cluster> clusters = new ArrayList<>();
        for (CyclePhase p : g.codeletsByPhase().keySet()) {
            Cluster c = new Cluster(MindGraphDot.phaseName(p));
            byPhase.put(p, c);
            clusters.add(c);
        }
        if (clusters.isEmpty()) {
            clusters.add(new Cluster(MindGraphDot.phaseName(null)));
        }
        Map<String, Cluster> clusterOf = clusterOf(g, byPhase, clusters);

        // the nodes, in stepped order: each codelet followed by the memories it is the first to write
        Map<String, ElkNode> elk = new HashMap<>();
        Map<String, List<String>> lines = new HashMap<>();
        for (MindGraph.Node n : modelOrder(g)) {
            ElkNode e = ElkGraphUtil.createNode(clusterOf.get(n.id()).node);
            e.setIdentifier(n.id());
            List<String> text = wrap(n.name(), WRAP);
            lines.put(n.id(), text);
            double[] size = size(n.kind(), text, measure);
            e.setDimensions(size[0], size[1]);
            e.setProperty(CoreOptions.PORT_CONSTRAINTS, PortConstraints.FIXED_SIDE);
            elk.put(n.id(), e);
        }

        List<MindGraph.Edge> edges = g.edges();
        List<List<Piece>> pieces = pieces(edges, elk, clusterOf);

        // pass 1: each cluster on its own, left to right
        LayeredLayoutProvider layered = new LayeredLayoutProvider();
        layoutEach(layered, clusters);

        // pass 2: the clusters with their ports fixed, top to bottom
        ElkNode top = ElkGraphUtil.createGraph();
        configure(top, Direction.DOWN);
        top.setProperty(LayeredOptions.SPACING_NODE_NODE_BETWEEN_LAYERS, 34.0);
        top.setProperty(LayeredOptions.NODE_PLACEMENT_STRATEGY, NodePlacementStrategy.SIMPLE);
        Map<ElkPort, ElkPort> topPort = topLevel(top, clusters);
        Map<List<ElkPort>, ElkEdge> made = topEdges(pieces, topPort);
        orderPhases(clusters, made);
        layered.layout(top, new BasicProgressMonitor());

        // absolute coordinates
        double ox = MARGIN;
        double oy = TOP;
        for (int k = 0; k < clusters.size(); k++) {
            Cluster c = clusters.get(k);
            c.x = ox + c.top.getX();
            c.y = oy + c.top.getY();
            bands.add(new Band(c.label, c.x, c.x + c.top.getWidth(), c.y, c.y + c.top.getHeight()));
        }
        for (MindGraph.Node n : g.nodes()) {
            ElkNode e = elk.get(n.id());
            Cluster c = clusterOf.get(n.id());
            nodes.put(n.id(), new Placed(n, clusters.indexOf(c), c.x + e.getX(), c.y + e.getY(), e.getWidth(),
                    e.getHeight(), lines.get(n.id())));
        }
        for (int i = 0; i < edges.size(); i++) {
            List<Point2D.Double> pts = new ArrayList<>();
            for (Piece p : pieces.get(i)) {
                double dx = p.cluster() == null ? ox : p.cluster().x;
                double dy = p.cluster() == null ? oy : p.cluster().y;
                append(pts, p.edge(), dx, dy);
            }
            routes.add(new Route(edges.get(i), simplify(pts), g.readsPreviousCycle(edges.get(i))));
        }
        for (Cluster c : clusters) {
            for (ElkEdge e : c.node.getContainedEdges()) {
                addJunctions(e, c.x, c.y);
            }
        }
        for (ElkEdge e : made.values()) {
            addJunctions(e, ox, oy);
        }
        width = Math.ceil(ox + top.getWidth() + MARGIN);
        height = Math.ceil(oy + top.getHeight() + MARGIN / 2);
    }

    /** @return each node's cluster: a codelet's phase, a memory's first writer's (else its first reader's) */
    private static Map<String, Cluster> clusterOf(MindGraph g, Map<CyclePhase, Cluster> byPhase, List<Cluster> clusters) {
        Map<String, Cluster> clusterOf = new HashMap<>();
        for (MindGraph.Node c : g.codelets()) {
            clusterOf.put(c.id(), byPhase.get(c.phase()));
        }
        for (MindGraph.Node m : g.memories()) {
            String writer = g.edges().stream().filter(e -> e.kind() != MindGraph.EdgeKind.INPUT && e.to().equals(m.id()))
                    .map(MindGraph.Edge::from).findFirst().orElse(null);
            String reader = g.edges().stream().filter(e -> e.kind() == MindGraph.EdgeKind.INPUT && e.from().equals(m.id()))
                    .map(MindGraph.Edge::to).findFirst().orElse(null);
            String at = writer != null ? writer : reader;
            clusterOf.put(m.id(), at == null ? clusters.get(0) : clusterOf.get(at));
        }
        return clusterOf;
    }

    /**
     * The ports (a memory's one out and one in, a codelet's one per edge) and each edge's pieces:
     * one within a cluster, or three across clusters (out of one, the top-level piece made in pass 2, into the other).
     */
    private static List<List<Piece>> pieces(List<MindGraph.Edge> edges, Map<String, ElkNode> elk,
            Map<String, Cluster> clusterOf) {
        Map<String, ElkPort> memoryOut = new HashMap<>();
        Map<String, ElkPort> memoryIn = new HashMap<>();
        List<List<Piece>> pieces = new ArrayList<>();
        for (MindGraph.Edge e : edges) {
            boolean read = e.kind() == MindGraph.EdgeKind.INPUT;
            String memory = read ? e.from() : e.to();
            String codelet = read ? e.to() : e.from();
            ElkPort codeletPort = port(elk.get(codelet), read ? PortSide.WEST : PortSide.EAST);
            ElkPort memoryPort = read ? memoryOut.computeIfAbsent(memory, k -> port(elk.get(k), PortSide.EAST))
                    : memoryIn.computeIfAbsent(memory, k -> port(elk.get(k), PortSide.WEST));
            ElkPort from = read ? memoryPort : codeletPort;
            ElkPort to = read ? codeletPort : memoryPort;
            Cluster a = clusterOf.get(e.from());
            Cluster b = clusterOf.get(e.to());
            List<Piece> ps = new ArrayList<>();
            if (a == b) {
                ps.add(new Piece(edge(from, to), a));
            } else {
                ElkPort exit = a.out.get(from);
                if (exit == null) {
                    exit = port(a.node, PortSide.EAST);
                    a.out.put(from, exit);
                    ps.add(new Piece(edge(from, exit), a));
                } else {
                    ps.add(new Piece(existing(from, exit), a));
                }
                ElkPort entry = b.in.get(from);
                boolean fresh = entry == null;
                if (fresh) {
                    entry = port(b.node, PortSide.WEST);
                    b.in.put(from, entry);
                }
                ps.add(new Piece(null, null)); // the top-level piece, made in pass 2
                ps.add(new Piece(fresh ? edge(entry, to) : existingOrNew(entry, to), b));
            }
            pieces.add(ps);
        }
        return pieces;
    }

    /** Pass 1: lays out each cluster on its own, left to right. */
    private static void layoutEach(LayeredLayoutProvider layered, List<Cluster> clusters) {
        for (Cluster c : clusters) {
            configure(c.node, Direction.RIGHT);
            c.node.setProperty(CoreOptions.PORT_CONSTRAINTS, PortConstraints.FIXED_SIDE);
            c.node.setProperty(CoreOptions.PADDING, new ElkPadding(BAND_LABEL + 8, 14, 12, 14));
            layered.layout(c.node, new BasicProgressMonitor());
        }
    }

    /** @return for each cluster's port, its copy on the cluster's node in the top-level graph */
    private static Map<ElkPort, ElkPort> topLevel(ElkNode top, List<Cluster> clusters) {
        Map<ElkPort, ElkPort> topPort = new HashMap<>();
        for (Cluster c : clusters) {
            c.top = ElkGraphUtil.createNode(top);
            c.top.setIdentifier(c.label);
            c.top.setDimensions(c.node.getWidth(), c.node.getHeight());
            c.top.setProperty(CoreOptions.PORT_CONSTRAINTS, PortConstraints.FIXED_POS);
            for (ElkPort p : concat(c.out.values(), c.in.values())) {
                ElkPort q = ElkGraphUtil.createPort(c.top);
                q.setDimensions(p.getWidth(), p.getHeight());
                q.setLocation(p.getX(), p.getY());
                q.setProperty(CoreOptions.PORT_SIDE, p.getProperty(CoreOptions.PORT_SIDE));
                topPort.put(p, q);
            }
        }
        return topPort;
    }

    /** @return the top-level edges, one per pair of cluster ports, each set as its edges' middle piece */
    private static Map<List<ElkPort>, ElkEdge> topEdges(List<List<Piece>> pieces, Map<ElkPort, ElkPort> topPort) {
        Map<List<ElkPort>, ElkEdge> made = new LinkedHashMap<>();
        for (int i = 0; i < pieces.size(); i++) {
            List<Piece> ps = pieces.get(i);
            if (ps.size() == 1) {
                continue;
            }
            ElkPort exit = (ElkPort) ps.get(0).edge().getTargets().get(0);
            ElkPort entry = (ElkPort) ps.get(2).edge().getSources().get(0);
            ElkEdge t = made.computeIfAbsent(List.of(exit, entry), k -> ElkGraphUtil.createSimpleEdge(topPort.get(exit), topPort.get(entry)));
            ps.set(1, new Piece(t, null));
        }
        return made;
    }

    /** Keeps the phases in cycle order even where no wire joins one to the next: an edge that is not drawn. */
    private static void orderPhases(List<Cluster> clusters, Map<List<ElkPort>, ElkEdge> made) {
        for (int k = 0; k + 1 < clusters.size(); k++) {
            Cluster a = clusters.get(k);
            Cluster b = clusters.get(k + 1);
            boolean joined = made.keySet().stream().anyMatch(ends -> a.out.containsValue(ends.get(0))
                    && b.in.containsValue(ends.get(1)));
            if (!joined) {
                ElkPort below = ElkGraphUtil.createPort(a.top);
                below.setLocation(a.top.getWidth() / 2, a.top.getHeight());
                below.setProperty(CoreOptions.PORT_SIDE, PortSide.SOUTH);
                ElkPort above = ElkGraphUtil.createPort(b.top);
                above.setLocation(b.top.getWidth() / 2, 0);
                above.setProperty(CoreOptions.PORT_SIDE, PortSide.NORTH);
                ElkGraphUtil.createSimpleEdge(below, above);
            }
        }
    }

    private static <T> List<T> concat(java.util.Collection<T> a, java.util.Collection<T> b) {
        List<T> out = new ArrayList<>(a);
        out.addAll(b);
        return out;
    }

    private static void configure(ElkNode graph, Direction direction) {
        graph.setProperty(CoreOptions.DIRECTION, direction);
        graph.setProperty(CoreOptions.EDGE_ROUTING, EdgeRouting.ORTHOGONAL);
        graph.setProperty(CoreOptions.RANDOM_SEED, 1);
        graph.setProperty(CoreOptions.SPACING_NODE_NODE, 14.0);
        graph.setProperty(CoreOptions.SPACING_EDGE_EDGE, 7.0);
        graph.setProperty(CoreOptions.SPACING_EDGE_NODE, 10.0);
        graph.setProperty(LayeredOptions.SPACING_NODE_NODE_BETWEEN_LAYERS, 40.0);
        graph.setProperty(LayeredOptions.SPACING_EDGE_NODE_BETWEEN_LAYERS, 12.0);
        graph.setProperty(LayeredOptions.SPACING_EDGE_EDGE_BETWEEN_LAYERS, 7.0);
        graph.setProperty(LayeredOptions.CYCLE_BREAKING_STRATEGY, CycleBreakingStrategy.MODEL_ORDER);
        graph.setProperty(LayeredOptions.FEEDBACK_EDGES, true);
        graph.setProperty(LayeredOptions.THOROUGHNESS, 20);
        graph.setProperty(CoreOptions.SEPARATE_CONNECTED_COMPONENTS, false);
        graph.setProperty(CoreOptions.PADDING, new ElkPadding(0));
    }

    private static ElkPort port(ElkNode node, PortSide side) {
        ElkPort p = ElkGraphUtil.createPort(node);
        p.setDimensions(0, 0);
        p.setProperty(CoreOptions.PORT_SIDE, side);
        return p;
    }

    private static ElkEdge edge(ElkPort from, ElkPort to) {
        return ElkGraphUtil.createSimpleEdge(from, to);
    }

    /** The edge from {@code from} to {@code to} made for an earlier edge of the graph. */
    private static ElkEdge existing(ElkPort from, ElkPort to) {
        for (ElkEdge e : from.getOutgoingEdges()) {
            if (e.getTargets().get(0) == to) {
                return e;
            }
        }
        throw new IllegalStateException("no edge " + from + " -> " + to);
    }

    private static ElkEdge existingOrNew(ElkPort from, ElkPort to) {
        for (ElkEdge e : from.getOutgoingEdges()) {
            if (e.getTargets().get(0) == to) {
                return e;
            }
        }
        return edge(from, to);
    }

    private static void append(List<Point2D.Double> pts, ElkEdge e, double dx, double dy) {
        ElkEdgeSection s = e.getSections().get(0);
        pts.add(new Point2D.Double(dx + s.getStartX(), dy + s.getStartY()));
        for (ElkBendPoint b : s.getBendPoints()) {
            pts.add(new Point2D.Double(dx + b.getX(), dy + b.getY()));
        }
        pts.add(new Point2D.Double(dx + s.getEndX(), dy + s.getEndY()));
    }

    private void addJunctions(ElkEdge e, double dx, double dy) {
        KVectorChain chain = e.getProperty(CoreOptions.JUNCTION_POINTS);
        if (chain == null) {
            return;
        }
        for (KVector v : chain) {
            Point2D.Double p = new Point2D.Double(dx + v.x, dy + v.y);
            if (junctions.stream().noneMatch(q -> q.distance(p) < 0.5)) {
                junctions.add(p);
            }
        }
    }

    /** Drops repeated points and points in the middle of a straight run. */
    static List<Point2D.Double> simplify(List<Point2D.Double> in) {
        List<Point2D.Double> out = new ArrayList<>();
        for (Point2D.Double p : in) {
            if (!out.isEmpty() && out.get(out.size() - 1).distance(p) < 1e-6) {
                continue;
            }
            int n = out.size();
            if (n >= 2) {
                Point2D.Double a = out.get(n - 2);
                Point2D.Double b = out.get(n - 1);
                boolean level = Math.abs(a.y - b.y) < 1e-6 && Math.abs(b.y - p.y) < 1e-6;
                boolean plumb = Math.abs(a.x - b.x) < 1e-6 && Math.abs(b.x - p.x) < 1e-6;
                if (level || plumb) {
                    out.set(n - 1, p);
                    continue;
                }
            }
            out.add(p);
        }
        return out;
    }

    /**
     * The model order ELK's cycle breaking follows: codelets in stepped order, each memory right
     * after the last codelet that writes it this cycle (so that only reads of the previous cycle's
     * value run against the order), memories nobody writes before their first reader, the rest last.
     */
    private static List<MindGraph.Node> modelOrder(MindGraph g) {
        Map<String, Integer> lastWriter = new HashMap<>();
        for (MindGraph.Edge e : g.edges()) {
            if (e.kind() != MindGraph.EdgeKind.INPUT) {
                lastWriter.merge(e.to(), g.node(e.from()).orElseThrow().index(), Math::max);
            }
        }
        List<MindGraph.Node> out = new ArrayList<>();
        java.util.Set<String> placed = new java.util.HashSet<>();
        for (MindGraph.Node c : g.codelets()) {
            for (String m : g.inputsOf(c.id())) {
                if (!lastWriter.containsKey(m) && placed.add(m)) {
                    out.add(g.node(m).orElseThrow());
                }
            }
            out.add(c);
            placed.add(c.id());
            for (MindGraph.Node m : g.memories()) {
                if (lastWriter.getOrDefault(m.id(), -1) == c.index() && placed.add(m.id())) {
                    out.add(m);
                }
            }
        }
        for (MindGraph.Node m : g.memories()) {
            if (placed.add(m.id())) {
                out.add(m);
            }
        }
        return out;
    }

    private static double[] size(MindGraph.NodeKind kind, List<String> text, TextMeasure m) {
        double w = text.stream().mapToDouble(m::width).max().orElse(0);
        double h = text.size() * m.lineHeight();
        return switch (kind) {
            case CODELET -> new double[] {Math.ceil(w + 2 * PAD_X), Math.ceil(h + 2 * PAD_Y)};
            case MEMORY_OBJECT -> new double[] {Math.ceil(w + 2 * PAD_X + 8), Math.ceil(h + 2 * PAD_Y)};
            case MEMORY_CONTAINER -> new double[] {Math.ceil(w + 2 * PAD_X + 20), Math.ceil(h + 2 * PAD_Y + 8)};
        };
    }

    /** Splits a name at spaces or camel-case humps into lines of about {@code max} characters. */
    static List<String> wrap(String name, int max) {
        List<String> words = new ArrayList<>(Arrays.asList(name.trim().split("\\s+")));
        if (words.size() == 1 && name.length() > max) {
            words = new ArrayList<>(Arrays.asList(name.split("(?<=[a-z])(?=[A-Z])")));
            List<String> lines = new ArrayList<>();
            StringBuilder sb = new StringBuilder();
            for (String w : words) {
                if (sb.length() > 0 && sb.length() + w.length() > max) {
                    lines.add(sb.toString());
                    sb.setLength(0);
                }
                sb.append(w);
            }
            lines.add(sb.toString());
            return lines;
        }
        List<String> lines = new ArrayList<>();
        StringBuilder sb = new StringBuilder();
        for (String w : words) {
            if (sb.length() > 0 && sb.length() + 1 + w.length() > max) {
                lines.add(sb.toString());
                sb.setLength(0);
            }
            if (sb.length() > 0) {
                sb.append(' ');
            }
            sb.append(w);
        }
        lines.add(sb.toString());
        return lines;
    }
}
