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
 * the previous cycle's value run right to left. A layout much wider than tall is then wrapped into
 * rows of whole phases, stacked top to bottom ({@link #ASPECT}). Pure geometry, measured with a
 * {@link TextMeasure} so that it does not depend on the fonts of the machine.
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

    /**
     * A laid-out edge: a polyline through {@code points}; segment i (from point i to i + 1) is drawn
     * straight where {@code straight.get(i)} (through a slot, or around the end of a row when the
     * layout wraps), else as a curve from column to column.
     */
    record Route(MindGraph.Edge edge, List<Point2D.Double> points, List<Boolean> straight, boolean feedback,
            boolean backward) {
    }

    /** The extent of a cycle phase: its columns' x range within its row's y range. */
    record Band(String label, double x0, double x1, double y0, double y1) {
    }

    static final double MARGIN = 24;
    static final double TOP = 64;          // room for the title and the phase labels
    static final double COLUMN_GAP = 44;
    static final double GAP = 14;
    static final double SLOT = 4;          // height of a dummy slot
    static final int WRAP = 18;            // characters per label line
    static final double PAD_X = 10;
    static final double PAD_Y = 7;
    /** The width/height the wrapped layout aims at: landscape, as a page or a slide is. */
    static final double ASPECT = 1.6;
    static final int MAX_ROWS = 4;
    static final double LANE = 7;          // between the lines that wrap from a row to the next
    static final double ROW_GAP = 20;      // between a row's lowest wrap lane and the next row

    final Map<String, Placed> nodes = new LinkedHashMap<>();
    final List<Route> routes = new ArrayList<>();
    final List<Band> bands = new ArrayList<>();
    /** Rows of the wrapped layout, each its first column; one row: {0}. */
    int[] rowStarts = {0};
    double width;
    double height;
    /** The column of each point of each route (parallel to {@link #routes}). */
    private final List<List<Integer>> pointColumns = new ArrayList<>();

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
        wrap(cols, x, w, columns);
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
            List<Integer> pc = new ArrayList<>();
            List<Boolean> straight = new ArrayList<>();
            pts.add(new Point2D.Double(backward ? edgeX(a, false) : edgeX(a, true), portY.get(i + ":0")));
            pc.add(a.column());
            for (int k = 1; k + 1 < chain.size(); k++) {
                Item s = chain.get(k);
                double y = s.cy();
                double left = x[s.column];
                double right = x[s.column] + w[s.column];
                pts.add(new Point2D.Double(backward ? right : left, y));
                pts.add(new Point2D.Double(backward ? left : right, y));
                pc.add(s.column);
                pc.add(s.column);
                straight.add(false);
                straight.add(true);
            }
            pts.add(new Point2D.Double(backward || same ? edgeX(b, true) : edgeX(b, false), portY.get(i + ":1")));
            pc.add(b.column());
            straight.add(false);
            routes.add(new Route(edges.get(i), pts, straight, g.readsPreviousCycle(edges.get(i)), backward));
            pointColumns.add(pc);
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
                x[r[1]] + w[r[1]] + COLUMN_GAP / 2 - 3, BAND_TOP, height - 6)));
        bandColumns.addAll(range.values());
    }

    static final double BAND_TOP = 32;
    private final List<int[]> bandColumns = new ArrayList<>();

    // ------------------------------------------------------------------ wrapping

    /**
     * Breaks a layout much wider than {@link #ASPECT} into rows stacked top to bottom, each a run of
     * whole phases (cut only between phase bands), as balanced in width as the phases allow, with
     * the number of rows whose drawing comes closest to the aspect ratio. An edge from one row to
     * the next leaves its row on the right, runs below it in a lane of its own and enters the next
     * row from the left.
     */
    private void wrap(List<List<Item>> cols, double[] x, double[] w, int columns) {
        List<Integer> cuts = new ArrayList<>(); // a row may start at these columns
        for (int c = 1; c < columns; c++) {
            boolean inside = false;
            boolean atBand = false;
            for (int[] r : bandColumns) {
                inside |= r[0] < c && c <= r[1];
                atBand |= r[0] == c;
            }
            if (!inside && atBand) {
                cuts.add(c);
            }
        }
        double[] top = new double[columns];
        double[] bottom = new double[columns];
        for (int c = 0; c < columns; c++) {
            top[c] = cols.get(c).stream().mapToDouble(it -> it.y).min().orElse(TOP);
            bottom[c] = cols.get(c).stream().mapToDouble(it -> it.y + it.h).max().orElse(TOP);
        }
        int[] best = {0};
        double bestScore = Math.abs(Math.log(width / height / ASPECT));
        for (int rows = 2; rows <= Math.min(MAX_ROWS, cuts.size() + 1); rows++) {
            int[] starts = balanced(cuts, rows, x, w, columns);
            double[] size = wrappedSize(starts, x, w, top, bottom, columns);
            double score = Math.abs(Math.log(size[0] / size[1] / ASPECT));
            if (score < bestScore - 1e-9) {
                bestScore = score;
                best = starts;
            }
        }
        if (best.length == 1) {
            return;
        }
        rowStarts = best;
        apply(best, x, w, top, bottom, columns);
    }

    /** @return the row starts (first 0) among {@code cuts} that give {@code rows} rows of the least widest row */
    private static int[] balanced(List<Integer> cuts, int rows, double[] x, double[] w, int columns) {
        int[] chosen = new int[rows - 1];
        int[] best = null;
        double bestWidest = Double.MAX_VALUE;
        int[] idx = new int[rows - 1];
        for (int i = 0; i < idx.length; i++) {
            idx[i] = i;
        }
        while (true) {
            for (int i = 0; i < idx.length; i++) {
                chosen[i] = cuts.get(idx[i]);
            }
            int[] starts = new int[rows];
            System.arraycopy(chosen, 0, starts, 1, rows - 1);
            double widest = 0;
            for (int r = 0; r < rows; r++) {
                int last = (r + 1 < rows ? starts[r + 1] : columns) - 1;
                widest = Math.max(widest, x[last] + w[last] - x[starts[r]]);
            }
            if (widest < bestWidest - 1e-9) {
                bestWidest = widest;
                best = starts;
            }
            int i = idx.length - 1;
            while (i >= 0 && idx[i] == cuts.size() - idx.length + i) {
                i--;
            }
            if (i < 0) {
                return best;
            }
            idx[i]++;
            for (int j = i + 1; j < idx.length; j++) {
                idx[j] = idx[j - 1] + 1;
            }
        }
    }

    private int row(int[] starts, int column) {
        int r = 0;
        while (r + 1 < starts.length && starts[r + 1] <= column) {
            r++;
        }
        return r;
    }

    /** The route segments that go from row r to row r + 1, per r, each as {route, segment}. */
    private List<List<int[]>> crossings(int[] starts) {
        List<List<int[]>> out = new ArrayList<>();
        for (int r = 0; r + 1 < starts.length; r++) {
            out.add(new ArrayList<>());
        }
        for (int i = 0; i < routes.size(); i++) {
            List<Integer> pc = pointColumns.get(i);
            for (int k = 0; k + 1 < pc.size(); k++) {
                int ra = row(starts, pc.get(k));
                int rb = row(starts, pc.get(k + 1));
                if (ra != rb) {
                    out.get(Math.min(ra, rb)).add(new int[] {i, k});
                }
            }
        }
        return out;
    }

    private double left(int[] starts) {
        int most = crossings(starts).stream().mapToInt(List::size).max().orElse(0);
        return MARGIN + (most == 0 ? 0 : 10 + LANE * most);
    }

    /** @return {width, height} of the layout wrapped at {@code starts} */
    private double[] wrappedSize(int[] starts, double[] x, double[] w, double[] top, double[] bottom, int columns) {
        List<List<int[]>> cross = crossings(starts);
        double left = left(starts);
        double wide = 0;
        double y = BAND_TOP;
        for (int r = 0; r < starts.length; r++) {
            int first = starts[r];
            int last = (r + 1 < starts.length ? starts[r + 1] : columns) - 1;
            int lanes = r < cross.size() ? cross.get(r).size() : 0;
            wide = Math.max(wide, left + x[last] + w[last] - x[first] + (lanes == 0 ? 0 : 10 + LANE * lanes) + MARGIN);
            double h = rowBottom(first, last, bottom) - rowTop(first, last, top);
            y += (TOP - BAND_TOP) + h + 6 + (r + 1 < starts.length ? (lanes == 0 ? 0 : 10 + LANE * lanes) + ROW_GAP : 0);
        }
        return new double[] {wide, y + MARGIN};
    }

    private static double rowTop(int first, int last, double[] top) {
        double t = Double.MAX_VALUE;
        for (int c = first; c <= last; c++) {
            t = Math.min(t, top[c]);
        }
        return t;
    }

    private static double rowBottom(int first, int last, double[] bottom) {
        double b = 0;
        for (int c = first; c <= last; c++) {
            b = Math.max(b, bottom[c]);
        }
        return b;
    }

    /** Moves every node, route point and band into its row, and routes the edges between rows. */
    private void apply(int[] starts, double[] x, double[] w, double[] top, double[] bottom, int columns) {
        List<List<int[]>> cross = crossings(starts);
        double left = left(starts);
        int rows = starts.length;
        tuckSlots(starts, top, bottom, columns);
        double[] dx = new double[rows];
        double[] dy = new double[rows];
        double[] bandTop = new double[rows];
        double[] bandBottom = new double[rows];
        double[] rowRight = new double[rows];
        double y = BAND_TOP;
        double wide = 0;
        for (int r = 0; r < rows; r++) {
            int first = starts[r];
            int last = (r + 1 < rows ? starts[r + 1] : columns) - 1;
            int lanes = r < cross.size() ? cross.get(r).size() : 0;
            double t = rowTop(first, last, top);
            double h = rowBottom(first, last, bottom) - t;
            dx[r] = left - x[first];
            bandTop[r] = y;
            dy[r] = y + (TOP - BAND_TOP) - t;
            bandBottom[r] = y + (TOP - BAND_TOP) + h + 6;
            rowRight[r] = x[last] + w[last] + dx[r] + COLUMN_GAP / 2;
            wide = Math.max(wide, rowRight[r] + (lanes == 0 ? 0 : 10 + LANE * lanes) + MARGIN);
            y = bandBottom[r] + (r + 1 < rows ? (lanes == 0 ? 0 : 10 + LANE * lanes) + ROW_GAP : 0);
        }
        width = wide;
        height = y + MARGIN;
        for (Map.Entry<String, Placed> e : nodes.entrySet()) {
            Placed p = e.getValue();
            int r = row(starts, p.column());
            e.setValue(new Placed(p.node(), p.column(), p.x() + dx[r], p.y() + dy[r], p.w(), p.h(), p.lines()));
        }
        List<Band> moved = new ArrayList<>();
        for (int b = 0; b < bands.size(); b++) {
            Band band = bands.get(b);
            int r = row(starts, bandColumns.get(b)[0]);
            moved.add(new Band(band.label(), band.x0() + dx[r], band.x1() + dx[r], bandTop[r], bandBottom[r]));
        }
        bands.clear();
        bands.addAll(moved);
        // lanes: the segment whose upper end is highest takes the outermost lane on the right and the
        // lowest below the row, and the innermost on the left, so that the lanes do not cross there
        java.util.Map<String, double[]> lane = new java.util.HashMap<>(); // "route:segment" -> {right x, below y, left x}
        for (int r = 0; r < cross.size(); r++) {
            List<int[]> segs = new ArrayList<>(cross.get(r));
            int row = r;
            segs.sort(java.util.Comparator.comparingDouble(s -> upperY(s, starts, row, dy)));
            int n = segs.size();
            for (int j = 0; j < n; j++) {
                int outer = n - 1 - j;
                lane.put(segs.get(j)[0] + ":" + segs.get(j)[1], new double[] {rowRight[r] - COLUMN_GAP / 2 + 10
                    + LANE * outer, bandBottom[r] + 10 + LANE * outer, left - 10 - LANE * j});
            }
        }
        List<Route> out = new ArrayList<>();
        for (int i = 0; i < routes.size(); i++) {
            Route route = routes.get(i);
            List<Integer> pc = pointColumns.get(i);
            List<Point2D.Double> pts = new ArrayList<>();
            List<Boolean> straight = new ArrayList<>();
            for (int k = 0; k < pc.size(); k++) {
                Point2D.Double p = route.points().get(k);
                int r = row(starts, pc.get(k));
                Point2D.Double q = new Point2D.Double(p.x + dx[r], p.y + dy[r]);
                if (k > 0) {
                    int rp = row(starts, pc.get(k - 1));
                    double[] l = lane.get(i + ":" + (k - 1));
                    if (rp != r && l != null) {
                        Point2D.Double from = pts.get(pts.size() - 1);
                        boolean down = r > rp;
                        // down: out to the right, below the row, back to the left, into the next row
                        double[][] via = down
                                ? new double[][] {{l[0], from.y}, {l[0], l[1]}, {l[2], l[1]}, {l[2], q.y}}
                                : new double[][] {{l[2], from.y}, {l[2], l[1]}, {l[0], l[1]}, {l[0], q.y}};
                        for (double[] v : via) {
                            pts.add(new Point2D.Double(v[0], v[1]));
                            straight.add(true);
                        }
                        straight.add(true);
                        pts.add(q);
                        continue;
                    }
                    straight.add(route.straight().get(k - 1));
                }
                pts.add(q);
            }
            out.add(new Route(route.edge(), pts, straight, route.feedback(), route.backward()));
        }
        routes.clear();
        routes.addAll(out);
    }

    /**
     * In each row, moves the lines that pass above (below) all of the row's nodes to just above
     * (below) them, one lane apart, the nearest first: a long edge crossing a row would otherwise
     * keep the height it had in the unwrapped layout and leave the row tall and empty. Then sets
     * each column's top and bottom to what its row now holds.
     */
    private void tuckSlots(int[] starts, double[] top, double[] bottom, int columns) {
        int rows = starts.length;
        double[] nodeTop = new double[rows];
        double[] nodeBottom = new double[rows];
        java.util.Arrays.fill(nodeTop, Double.MAX_VALUE);
        java.util.Arrays.fill(nodeBottom, -Double.MAX_VALUE);
        for (Placed p : nodes.values()) {
            int r = row(starts, p.column());
            nodeTop[r] = Math.min(nodeTop[r], p.y());
            nodeBottom[r] = Math.max(nodeBottom[r], p.y() + p.h());
        }
        double[] rowTop = nodeTop.clone();
        double[] rowBottom = nodeBottom.clone();
        for (int r = 0; r < rows; r++) {
            if (nodeTop[r] == Double.MAX_VALUE) {
                continue;
            }
            List<List<Point2D.Double>> above = new ArrayList<>();
            List<List<Point2D.Double>> below = new ArrayList<>();
            for (int i = 0; i < routes.size(); i++) {
                List<Point2D.Double> pts = routes.get(i).points();
                List<Integer> pc = pointColumns.get(i);
                List<Point2D.Double> inRow = new ArrayList<>();
                for (int k = 1; k + 1 < pts.size(); k++) {
                    if (row(starts, pc.get(k)) == r) {
                        inRow.add(pts.get(k));
                    }
                }
                double t = nodeTop[r];
                double b = nodeBottom[r];
                if (!inRow.isEmpty() && inRow.stream().allMatch(p -> p.y < t - GAP / 2)) {
                    above.add(inRow);
                } else if (!inRow.isEmpty() && inRow.stream().allMatch(p -> p.y > b + GAP / 2)) {
                    below.add(inRow);
                }
            }
            above.sort(Comparator.comparingDouble(l -> -l.stream().mapToDouble(p -> p.y).max().orElse(0)));
            below.sort(Comparator.comparingDouble(l -> l.stream().mapToDouble(p -> p.y).min().orElse(0)));
            for (int j = 0; j < above.size(); j++) {
                double y = nodeTop[r] - GAP - LANE * j;
                above.get(j).forEach(p -> p.y = y);
                rowTop[r] = Math.min(rowTop[r], y - SLOT);
            }
            for (int j = 0; j < below.size(); j++) {
                double y = nodeBottom[r] + GAP + LANE * j;
                below.get(j).forEach(p -> p.y = y);
                rowBottom[r] = Math.max(rowBottom[r], y + SLOT);
            }
        }
        for (int c = 0; c < columns; c++) {
            int r = row(starts, c);
            if (rowTop[r] != Double.MAX_VALUE) {
                top[c] = rowTop[r];
                bottom[c] = rowBottom[r];
            }
        }
    }

    /** @return the y, in the wrapped layout, of a crossing segment's end in the upper row */
    private double upperY(int[] seg, int[] starts, int upper, double[] dy) {
        List<Integer> pc = pointColumns.get(seg[0]);
        int k = row(starts, pc.get(seg[1])) == upper ? seg[1] : seg[1] + 1;
        return routes.get(seg[0]).points().get(k).y + dy[upper];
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
