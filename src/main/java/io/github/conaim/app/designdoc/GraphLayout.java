package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import io.github.conaim.core.CyclePhase;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A layered left-to-right layout of a {@link MindGraph} for {@link MindGraphPng}: columns by
 * cycle phase (within a phase, a codelet sits right of the memories it reads), memories in the
 * column after their first writer, long edges routed through reserved slots in the columns they
 * cross (a simple Sugiyama layout: dummy slots, barycentre ordering, balanced stacking). Reads of
 * the previous cycle's value run right to left. Pure geometry, measured with a {@link TextMeasure}
 * so that it does not depend on the fonts of the machine.
 */
final class GraphLayout {

    /** Measures label text. */
    interface TextMeasure {
        /** @return the width of one line of text, px */
        double width(String line);

        /** @return the height of one line, px */
        double lineHeight();
    }

    /** A laid-out node. */
    record Placed(MindGraph.Node node, int column, double x, double y, double w, double h, List<String> lines) {
        double cx() {
            return x + w / 2;
        }

        double cy() {
            return y + h / 2;
        }
    }

    /** A laid-out edge: a polyline whose segments between columns are drawn as curves. */
    record Route(MindGraph.Edge edge, List<Point2D.Double> points, boolean feedback, boolean backward) {
    }

    /** The horizontal extent of a cycle phase. */
    record Band(String label, double x0, double x1) {
    }

    static final double MARGIN = 24;
    static final double TOP = 64;          // room for the title and the phase labels
    static final double COLUMN_GAP = 44;
    static final double GAP = 14;
    static final double SLOT = 4;          // height of a dummy slot
    static final int WRAP = 18;            // characters per label line
    static final double PAD_X = 10;
    static final double PAD_Y = 7;

    final Map<String, Placed> nodes = new LinkedHashMap<>();
    final List<Route> routes = new ArrayList<>();
    final List<Band> bands = new ArrayList<>();
    double width;
    double height;

    /** An item of a column: a node, or a slot an edge passes through. */
    private static final class Item {
        final MindGraph.Node node;   // null for a slot
        final int edge;              // edge index for a slot
        final int column;
        double pos;                  // order key
        double y;
        double h;
        double w;
        List<String> lines = List.of();
        final List<Item> left = new ArrayList<>();
        final List<Item> right = new ArrayList<>();

        Item(MindGraph.Node node, int edge, int column) {
            this.node = node;
            this.edge = edge;
            this.column = column;
        }

        double cy() {
            return y + h / 2;
        }
    }

    private GraphLayout() {
    }

    static GraphLayout of(MindGraph g, TextMeasure measure) {
        GraphLayout l = new GraphLayout();
        l.build(g, measure);
        return l;
    }

    private void build(MindGraph g, TextMeasure measure) {
        Map<String, Integer> col = columns(g);
        int columns = col.values().stream().mapToInt(Integer::intValue).max().orElse(0) + 1;
        List<List<Item>> cols = new ArrayList<>();
        for (int c = 0; c < columns; c++) {
            cols.add(new ArrayList<>());
        }
        Map<String, Item> items = new HashMap<>();
        for (MindGraph.Node n : order(g)) {
            Item it = new Item(n, -1, col.get(n.id()));
            items.put(n.id(), it);
            cols.get(it.column).add(it);
        }
        // chains of items along each edge, with a slot in every column it crosses
        List<List<Item>> chains = new ArrayList<>();
        List<MindGraph.Edge> edges = g.edges();
        for (int i = 0; i < edges.size(); i++) {
            Item a = items.get(edges.get(i).from());
            Item b = items.get(edges.get(i).to());
            List<Item> chain = new ArrayList<>();
            chain.add(a);
            int step = b.column > a.column ? 1 : -1;
            for (int c = a.column + step; b.column != a.column && c != b.column; c += step) {
                Item slot = new Item(null, i, c);
                cols.get(c).add(slot);
                chain.add(slot);
            }
            chain.add(b);
            for (int k = 0; k + 1 < chain.size(); k++) {
                link(chain.get(k), chain.get(k + 1));
            }
            chains.add(chain);
        }
        orderColumns(cols);
        size(cols, measure);
        double[] x = new double[columns];
        double[] w = new double[columns];
        double cursor = MARGIN;
        for (int c = 0; c < columns; c++) {
            w[c] = cols.get(c).stream().filter(it -> it.node != null).mapToDouble(it -> it.w).max().orElse(24);
            x[c] = cursor;
            cursor += w[c] + COLUMN_GAP;
        }
        for (int c = 0; c < columns; c++) {
            for (Item it : cols.get(c)) {
                if (it.node == null) {
                    it.w = w[c];
                }
            }
        }
        stack(cols);
        double bottom = 0;
        for (List<Item> column : cols) {
            for (Item it : column) {
                bottom = Math.max(bottom, it.y + it.h);
            }
        }
        width = cursor - COLUMN_GAP + MARGIN;
        height = bottom + MARGIN;

        for (List<Item> column : cols) {
            for (Item it : column) {
                if (it.node != null) {
                    double nx = x[it.column] + (w[it.column] - it.w) / 2;
                    nodes.put(it.node.id(), new Placed(it.node, it.column, nx, it.y, it.w, it.h, it.lines));
                }
            }
        }
        routes(g, chains, x, w);
        bands(g, col, x, w);
    }

    /** Column of every node: phases left to right, readers right of what they read this cycle. */
    static Map<String, Integer> columns(MindGraph g) {
        Map<String, Integer> col = new HashMap<>();
        int maxUsed = -1;
        for (List<MindGraph.Node> group : g.codeletsByPhase().values()) {
            int start = maxUsed + 1;
            for (MindGraph.Node c : group) {
                int k = start;
                for (MindGraph.Edge e : g.edges()) {
                    if (e.kind() == MindGraph.EdgeKind.INPUT && e.to().equals(c.id()) && !g.readsPreviousCycle(e)
                            && col.containsKey(e.from())) {
                        k = Math.max(k, col.get(e.from()) + 1);
                    }
                }
                col.put(c.id(), k);
                maxUsed = Math.max(maxUsed, k);
                for (MindGraph.Edge e : g.edges()) {
                    if (e.kind() != MindGraph.EdgeKind.INPUT && e.from().equals(c.id())) {
                        int m = Math.max(col.getOrDefault(e.to(), Integer.MIN_VALUE), k + 1);
                        col.put(e.to(), m);
                        maxUsed = Math.max(maxUsed, m);
                    }
                }
            }
        }
        // memories no codelet writes: just left of their first reader; unconnected ones at the end
        for (MindGraph.Node m : g.memories()) {
            if (!col.containsKey(m.id())) {
                int reader = g.edges().stream().filter(e -> e.from().equals(m.id()))
                        .mapToInt(e -> col.get(e.to())).min().orElse(Integer.MIN_VALUE);
                col.put(m.id(), reader == Integer.MIN_VALUE ? maxUsed + 1 : reader - 1);
            }
        }
        int min = col.values().stream().mapToInt(Integer::intValue).min().orElse(0);
        if (min != 0) {
            col.replaceAll((k, v) -> v - min);
        }
        return col;
    }

    /** Initial order: codelets in stepped order, each followed by the memories it writes first. */
    private static List<MindGraph.Node> order(MindGraph g) {
        List<MindGraph.Node> out = new ArrayList<>(g.codelets());
        out.addAll(g.memories());
        Map<String, Integer> key = new HashMap<>();
        for (MindGraph.Node c : g.codelets()) {
            key.put(c.id(), 2 * c.index());
        }
        for (MindGraph.Edge e : g.edges()) {
            MindGraph.Node c = g.node(e.kind() == MindGraph.EdgeKind.INPUT ? e.to() : e.from()).orElseThrow();
            String memory = e.kind() == MindGraph.EdgeKind.INPUT ? e.from() : e.to();
            key.putIfAbsent(memory, 2 * c.index() + 1);
        }
        out.sort(Comparator.comparingInt((MindGraph.Node n) -> key.getOrDefault(n.id(), Integer.MAX_VALUE)));
        return out;
    }

    private static void link(Item a, Item b) {
        if (a.column < b.column) {
            a.right.add(b);
            b.left.add(a);
        } else if (a.column > b.column) {
            a.left.add(b);
            b.right.add(a);
        }
    }

    /** Barycentre sweeps; keeps the order with the fewest crossings. */
    private static void orderColumns(List<List<Item>> cols) {
        renumber(cols);
        List<List<Item>> best = snapshot(cols);
        long bestCrossings = crossings(cols);
        for (int iter = 0; iter < 12 && bestCrossings > 0; iter++) {
            boolean down = iter % 2 == 0;
            for (int k = 1; k < cols.size(); k++) {
                int c = down ? k : cols.size() - 1 - k;
                List<Item> column = cols.get(c);
                Map<Item, Double> bary = new HashMap<>();
                for (Item it : column) {
                    List<Item> nb = down ? it.left : it.right;
                    bary.put(it, nb.isEmpty() ? it.pos : nb.stream().mapToDouble(n -> n.pos).average().orElse(it.pos));
                }
                column.sort(Comparator.comparingDouble(bary::get));
                for (int i = 0; i < column.size(); i++) {
                    column.get(i).pos = i;
                }
            }
            long now = crossings(cols);
            if (now < bestCrossings) {
                bestCrossings = now;
                best = snapshot(cols);
            }
        }
        for (int c = 0; c < cols.size(); c++) {
            cols.get(c).clear();
            cols.get(c).addAll(best.get(c));
        }
        renumber(cols);
    }

    private static void renumber(List<List<Item>> cols) {
        for (List<Item> column : cols) {
            for (int i = 0; i < column.size(); i++) {
                column.get(i).pos = i;
            }
        }
    }

    private static List<List<Item>> snapshot(List<List<Item>> cols) {
        List<List<Item>> s = new ArrayList<>();
        cols.forEach(c -> s.add(new ArrayList<>(c)));
        return s;
    }

    /** Crossings between adjacent columns, counting each pair of links once. */
    static long crossingsOf(List<int[]> links) {
        long n = 0;
        for (int i = 0; i < links.size(); i++) {
            for (int j = i + 1; j < links.size(); j++) {
                int[] a = links.get(i);
                int[] b = links.get(j);
                if ((a[0] - b[0]) * (long) (a[1] - b[1]) < 0) {
                    n++;
                }
            }
        }
        return n;
    }

    private static long crossings(List<List<Item>> cols) {
        long n = 0;
        for (int c = 0; c + 1 < cols.size(); c++) {
            List<Item> column = cols.get(c);
            List<int[]> links = new ArrayList<>();
            for (int i = 0; i < column.size(); i++) {
                for (Item r : column.get(i).right) {
                    links.add(new int[] {i, cols.get(c + 1).indexOf(r)});
                }
            }
            n += crossingsOf(links);
        }
        return n;
    }

    private static void size(List<List<Item>> cols, TextMeasure m) {
        for (List<Item> column : cols) {
            for (Item it : column) {
                if (it.node == null) {
                    it.h = SLOT;
                    continue;
                }
                it.lines = wrap(it.node.name(), WRAP);
                double text = it.lines.stream().mapToDouble(m::width).max().orElse(0);
                double textH = it.lines.size() * m.lineHeight();
                switch (it.node.kind()) {
                    case CODELET -> {
                        it.w = text + 2 * PAD_X;
                        it.h = textH + 2 * PAD_Y;
                    }
                    case MEMORY_OBJECT -> {
                        it.w = text * 1.22 + 2 * PAD_X;
                        it.h = textH * 1.3 + 2 * PAD_Y;
                    }
                    case MEMORY_CONTAINER -> {
                        it.w = text + 2 * PAD_X + 26;
                        it.h = textH + 2 * PAD_Y + 14;
                    }
                }
            }
        }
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

    /** Stacks each column and pulls items towards their neighbours, keeping order and gaps. */
    private static void stack(List<List<Item>> cols) {
        // start from stacks centred on one axis, so that small groups do not sink to the bottom
        double tallest = cols.stream().mapToDouble(GraphLayout::stackHeight).max().orElse(0);
        for (List<Item> column : cols) {
            double y = TOP + (tallest - stackHeight(column)) / 2;
            for (Item it : column) {
                it.y = y;
                y += it.h + gap(it);
            }
        }
        for (int iter = 0; iter < 16; iter++) {
            boolean down = iter % 2 == 0;
            for (int k = 0; k < cols.size(); k++) {
                List<Item> column = cols.get(down ? k : cols.size() - 1 - k);
                int n = column.size();
                double[] want = new double[n];
                for (int i = 0; i < n; i++) {
                    Item it = column.get(i);
                    List<Item> nb = new ArrayList<>(down ? it.left : it.right);
                    if (nb.isEmpty()) {
                        nb = down ? it.right : it.left;
                    }
                    want[i] = nb.isEmpty() ? it.y : nb.stream().mapToDouble(Item::cy).average().orElse(it.cy()) - it.h / 2;
                }
                double[] a = new double[n];
                for (int i = 0; i < n; i++) {
                    Item it = column.get(i);
                    a[i] = i == 0 ? want[i] : Math.max(want[i], a[i - 1] + column.get(i - 1).h + gap(column.get(i - 1)));
                }
                double[] b = new double[n];
                for (int i = n - 1; i >= 0; i--) {
                    Item it = column.get(i);
                    b[i] = i == n - 1 ? want[i] : Math.min(want[i], b[i + 1] - it.h - gap(it));
                }
                for (int i = 0; i < n; i++) {
                    column.get(i).y = (a[i] + b[i]) / 2;
                }
            }
        }
        double min = Double.MAX_VALUE;
        for (List<Item> column : cols) {
            for (Item it : column) {
                min = Math.min(min, it.y);
            }
        }
        double shift = TOP - min;
        for (List<Item> column : cols) {
            for (Item it : column) {
                it.y += shift;
            }
        }
        packComponents(cols);
    }

    /**
     * Lifts each connected part of the drawing as far up as its columns allow, keeping its own
     * shape: a part linked to the rest by nothing (the validation's motor and its fixed speeds)
     * would otherwise stay wherever the stacking left it.
     */
    private static void packComponents(List<List<Item>> cols) {
        Map<Item, Integer> comp = new HashMap<>();
        int n = 0;
        for (List<Item> column : cols) {
            for (Item start : column) {
                if (comp.containsKey(start)) {
                    continue;
                }
                List<Item> todo = new ArrayList<>(List.of(start));
                comp.put(start, n);
                while (!todo.isEmpty()) {
                    Item it = todo.remove(todo.size() - 1);
                    for (Item nb : concat(it.left, it.right)) {
                        if (comp.putIfAbsent(nb, n) == null) {
                            todo.add(nb);
                        }
                    }
                }
                n++;
            }
        }
        List<Integer> byTop = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            byTop.add(k);
        }
        byTop.sort(Comparator.comparingDouble(k -> comp.entrySet().stream().filter(e -> e.getValue().equals(k))
                .mapToDouble(e -> e.getKey().y).min().orElse(0)));
        for (int k : byTop) {
            double lift = Double.MAX_VALUE;
            for (List<Item> column : cols) {
                for (int i = 0; i < column.size(); i++) {
                    Item it = column.get(i);
                    if (comp.get(it) != k) {
                        continue;
                    }
                    if (i == 0) {
                        lift = Math.min(lift, it.y - TOP);
                    } else if (comp.get(column.get(i - 1)) != k) {
                        Item above = column.get(i - 1);
                        lift = Math.min(lift, it.y - (above.y + above.h + gap(above)));
                    }
                }
            }
            if (lift > 0 && lift != Double.MAX_VALUE) {
                for (Map.Entry<Item, Integer> e : comp.entrySet()) {
                    if (e.getValue() == k) {
                        e.getKey().y -= lift;
                    }
                }
            }
        }
    }

    private static List<Item> concat(List<Item> a, List<Item> b) {
        List<Item> out = new ArrayList<>(a);
        out.addAll(b);
        return out;
    }

    private static double stackHeight(List<Item> column) {
        return column.stream().mapToDouble(it -> it.h + gap(it)).sum();
    }

    private static double gap(Item it) {
        return it.node == null ? GAP / 2 : GAP;
    }

    private void routes(MindGraph g, List<List<Item>> chains, double[] x, double[] w) {
        // spread the ports of each node side by the height of the item the edge goes to next
        Map<String, List<int[]>> sides = new HashMap<>();
        List<MindGraph.Edge> edges = g.edges();
        for (int i = 0; i < edges.size(); i++) {
            List<Item> chain = chains.get(i);
            Item a = chain.get(0);
            Item b = chain.get(chain.size() - 1);
            boolean backward = b.column < a.column;
            boolean same = b.column == a.column;
            sides.computeIfAbsent(a.node.id() + (backward ? "|L" : "|R"), k -> new ArrayList<>()).add(new int[] {i, 0});
            sides.computeIfAbsent(b.node.id() + (backward || same ? "|R" : "|L"), k -> new ArrayList<>()).add(new int[] {i, 1});
        }
        Map<String, Double> portY = new HashMap<>();
        for (Map.Entry<String, List<int[]>> e : sides.entrySet()) {
            String id = e.getKey().substring(0, e.getKey().length() - 2);
            Placed p = nodes.get(id);
            List<int[]> list = e.getValue();
            list.sort(Comparator.comparingDouble(ie -> {
                List<Item> chain = chains.get(ie[0]);
                Item next = ie[1] == 0 ? chain.get(Math.min(1, chain.size() - 1)) : chain.get(Math.max(0, chain.size() - 2));
                return next.cy();
            }));
            double span = p.h() * (p.node().kind() == MindGraph.NodeKind.CODELET ? 0.7 : 0.5);
            for (int k = 0; k < list.size(); k++) {
                double f = list.size() == 1 ? 0.5 : (double) k / (list.size() - 1);
                portY.put(list.get(k)[0] + ":" + list.get(k)[1], p.cy() + (f - 0.5) * span);
            }
        }
        for (int i = 0; i < edges.size(); i++) {
            List<Item> chain = chains.get(i);
            Placed a = nodes.get(chain.get(0).node.id());
            Placed b = nodes.get(chain.get(chain.size() - 1).node.id());
            boolean backward = b.column() < a.column();
            boolean same = b.column() == a.column();
            List<Point2D.Double> pts = new ArrayList<>();
            pts.add(new Point2D.Double(backward ? edgeX(a, false) : edgeX(a, true), portY.get(i + ":0")));
            for (int k = 1; k + 1 < chain.size(); k++) {
                Item s = chain.get(k);
                double y = s.cy();
                double left = x[s.column];
                double right = x[s.column] + w[s.column];
                if (backward) {
                    pts.add(new Point2D.Double(right, y));
                    pts.add(new Point2D.Double(left, y));
                } else {
                    pts.add(new Point2D.Double(left, y));
                    pts.add(new Point2D.Double(right, y));
                }
            }
            pts.add(new Point2D.Double(backward || same ? edgeX(b, true) : edgeX(b, false), portY.get(i + ":1")));
            routes.add(new Route(edges.get(i), pts, g.readsPreviousCycle(edges.get(i)), backward));
        }
    }

    /** X where a horizontal line at the node's centre height leaves it (ellipses are inset a bit). */
    private static double edgeX(Placed p, boolean right) {
        double inset = p.node().kind() == MindGraph.NodeKind.MEMORY_OBJECT ? p.w() * 0.04 : 0;
        return right ? p.x() + p.w() - inset : p.x() + inset;
    }

    private void bands(MindGraph g, Map<String, Integer> col, double[] x, double[] w) {
        Map<String, int[]> range = new LinkedHashMap<>();
        for (Map.Entry<CyclePhase, List<MindGraph.Node>> e : g.codeletsByPhase().entrySet()) {
            String label = MindGraphDot.phaseName(e.getKey());
            for (MindGraph.Node c : e.getValue()) {
                extend(range, label, col.get(c.id()));
                for (MindGraph.Edge edge : g.edges()) {
                    if (edge.kind() != MindGraph.EdgeKind.INPUT && edge.from().equals(c.id())
                            && firstWriter(g, edge.to()).equals(c.id())) {
                        extend(range, label, col.get(edge.to()));
                    }
                }
            }
        }
        range.forEach((label, r) -> bands.add(new Band(label, x[r[0]] - COLUMN_GAP / 2 + 3,
                x[r[1]] + w[r[1]] + COLUMN_GAP / 2 - 3)));
    }

    private static String firstWriter(MindGraph g, String memory) {
        return g.edges().stream().filter(e -> e.kind() != MindGraph.EdgeKind.INPUT && e.to().equals(memory))
                .map(MindGraph.Edge::from).findFirst().orElse("");
    }

    private static void extend(Map<String, int[]> range, String label, int c) {
        int[] r = range.computeIfAbsent(label, k -> new int[] {c, c});
        r[0] = Math.min(r[0], c);
        r[1] = Math.max(r[1], c);
    }
}
