package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import io.github.conaim.core.CyclePhase;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Graphviz DOT text of a {@link MindGraph}: left to right, one cluster per cycle phase holding its
 * codelets (boxes) and the memories they are first to write (ellipses for memory objects, double
 * octagons for memory containers). Memories nobody writes sit in the cluster of their first reader.
 * Reads of the previous cycle's value are dashed and do not constrain the ranks; broadcasts are
 * dotted. Render with {@code dot -Tpng}; {@link MindGraphPng} draws a PNG without Graphviz.
 */
public final class MindGraphDot {

    private MindGraphDot() {
    }

    /**
     * @param graph the graph
     * @param title the graph's label, e.g. "EXP02: Attentive agent..."; may be empty
     * @return the DOT text
     */
    public static String render(MindGraph graph, String title) {
        StringBuilder sb = new StringBuilder();
        sb.append("digraph ").append(quote(title.isBlank() ? "mind" : title)).append(" {\n");
        sb.append("  graph [rankdir=LR, fontname=\"Helvetica\", fontsize=12, newrank=true, nodesep=0.25, ranksep=0.45");
        if (!title.isBlank()) {
            sb.append(", label=").append(quote(title)).append(", labelloc=t");
        }
        sb.append("];\n");
        sb.append("  node [fontname=\"Helvetica\", fontsize=10, style=filled];\n");
        sb.append("  edge [color=\"#555555\", arrowsize=0.7];\n");

        Map<String, String> cluster = memoryClusters(graph);
        Map<String, List<MindGraph.Node>> members = new LinkedHashMap<>();
        for (MindGraph.Node c : graph.codelets()) {
            members.computeIfAbsent(phaseName(c.phase()), k -> new ArrayList<>()).add(c);
        }
        for (MindGraph.Node m : graph.memories()) {
            String k = cluster.get(m.id());
            if (k != null) {
                members.computeIfAbsent(k, x -> new ArrayList<>()).add(m);
            }
        }
        int i = 0;
        for (Map.Entry<String, List<MindGraph.Node>> e : members.entrySet()) {
            sb.append("  subgraph ").append(quote("cluster_" + i++ + "_" + e.getKey())).append(" {\n");
            sb.append("    label=").append(quote(e.getKey())).append("; style=\"rounded,filled\"; fillcolor=\"#f4f4f4\";")
              .append(" color=\"#bbbbbb\";\n");
            for (MindGraph.Node n : e.getValue()) {
                sb.append("    ").append(node(n)).append('\n');
            }
            sb.append("  }\n");
        }
        for (MindGraph.Node m : graph.memories()) {
            if (!cluster.containsKey(m.id())) {
                sb.append("  ").append(node(m)).append('\n');
            }
        }
        for (MindGraph.Edge e : graph.edges()) {
            sb.append("  ").append(quote(e.from())).append(" -> ").append(quote(e.to()));
            if (graph.readsPreviousCycle(e)) {
                sb.append(" [style=dashed, color=\"#c0504d\", constraint=false, tooltip=\"previous cycle\"]");
            } else if (e.kind() == MindGraph.EdgeKind.BROADCAST) {
                sb.append(" [style=dotted]");
            }
            sb.append(";\n");
        }
        sb.append("}\n");
        return sb.toString();
    }

    private static String node(MindGraph.Node n) {
        String attrs = switch (n.kind()) {
            case CODELET -> "shape=box, fillcolor=\"#dbe9f6\"";
            case MEMORY_OBJECT -> "shape=ellipse, fillcolor=\"#fff2cc\"";
            case MEMORY_CONTAINER -> "shape=doubleoctagon, fillcolor=\"#fce4d6\"";
        };
        String label = n.id().equals(n.name()) ? "" : ", label=" + quote(n.name());
        return quote(n.id()) + " [" + attrs + label + "];";
    }

    /** Memory id to the phase cluster it is drawn in: that of its first writer, else its first reader. */
    static Map<String, String> memoryClusters(MindGraph graph) {
        Map<String, String> out = new LinkedHashMap<>();
        for (MindGraph.Edge e : graph.edges()) {
            if (e.kind() != MindGraph.EdgeKind.INPUT) {
                out.putIfAbsent(e.to(), phaseName(graph.node(e.from()).orElseThrow().phase()));
            }
        }
        for (MindGraph.Edge e : graph.edges()) {
            if (e.kind() == MindGraph.EdgeKind.INPUT) {
                out.putIfAbsent(e.from(), phaseName(graph.node(e.to()).orElseThrow().phase()));
            }
        }
        return out;
    }

    static String phaseName(CyclePhase p) {
        return p == null ? "phase unknown" : p.name();
    }

    /** @return s as a DOT quoted id, escaping quotes and backslashes */
    static String quote(String s) {
        return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"").replace("\n", "\\n") + "\"";
    }
}
