package io.github.conaim.piaget.design;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;

/**
 * Whether a deployed mind's graph is the declared temporal course: the same codelets, in the same
 * order and phases, the same memories of the same kinds, and the same edges (what each codelet
 * reads, writes and broadcasts to, compared as sets). Everything is compared by name; a name that
 * occurs twice in the mind is itself a difference.
 *
 * @param differences one line per difference, empty when they match
 */
public record CourseComparison(List<String> differences) {

    /** Copies the list. */
    public CourseComparison {
        differences = List.copyOf(differences);
    }

    /** @return whether the mind matches the course */
    public boolean matches() {
        return differences.isEmpty();
    }

    /**
     * @param course the declared course
     * @param graph  the graph of the deployed mind
     * @return the differences
     */
    public static CourseComparison compare(TemporalCourse course, MindGraph graph) {
        List<String> d = new ArrayList<>();
        Map<String, MindGraph.Node> codelets = uniqueByName(graph.codelets(), "codelet", d);
        Map<String, MindGraph.Node> memories = uniqueByName(graph.memories(), "memory", d);

        for (CourseStep s : course.steps()) {
            if (!codelets.containsKey(s.codelet())) {
                d.add("codelet '" + s.codelet() + "' is in the course but not in the mind");
            }
        }
        Set<String> declared = new LinkedHashSet<>(course.codelets());
        for (String name : codelets.keySet()) {
            if (!declared.contains(name)) {
                d.add("codelet '" + name + "' is in the mind but not in the course");
            }
        }
        for (DeclaredMemory m : course.memories()) {
            MindGraph.Node n = memories.get(m.name());
            if (n == null) {
                d.add("memory '" + m.name() + "' is in the course but not in the mind");
            } else if ((n.kind() == MindGraph.NodeKind.MEMORY_CONTAINER) != (m.kind() == MemoryKind.CONTAINER)) {
                d.add("memory '" + m.name() + "' is a " + kind(n.kind()) + " in the mind, the course declares a "
                        + (m.kind() == MemoryKind.CONTAINER ? "memory container" : "memory object"));
            }
        }
        for (String name : memories.keySet()) {
            if (course.memory(name).isEmpty()) {
                d.add("memory '" + name + "' is in the mind but not in the course");
            }
        }

        for (CourseStep s : course.steps()) {
            MindGraph.Node n = codelets.get(s.codelet());
            if (n == null) {
                continue;
            }
            if (n.phase() != null && n.phase() != s.phase()) {
                d.add("codelet '" + s.codelet() + "' runs in phase " + n.phase() + " in the mind, the course says " + s.phase());
            }
            compareEdges(d, s.codelet(), "reads", s.reads(), names(graph.inputsOf(n.id()), graph));
            compareEdges(d, s.codelet(), "writes", s.writes(), names(graph.outputsOf(n.id()), graph));
            compareEdges(d, s.codelet(), "broadcasts to", s.broadcasts(), names(graph.broadcastsOf(n.id()), graph));
        }

        List<String> mindOrder = graph.codelets().stream().map(MindGraph.Node::name).filter(declared::contains).toList();
        List<String> courseOrder = course.codelets().stream().filter(codelets::containsKey).toList();
        if (!mindOrder.equals(courseOrder)) {
            d.add("the mind runs the codelets in the order " + mindOrder + ", the course declares " + courseOrder);
        }
        return new CourseComparison(d);
    }

    private static Map<String, MindGraph.Node> uniqueByName(List<MindGraph.Node> nodes, String what, List<String> d) {
        Map<String, MindGraph.Node> out = new LinkedHashMap<>();
        Map<String, Integer> counts = new LinkedHashMap<>();
        for (MindGraph.Node n : nodes) {
            out.putIfAbsent(n.name(), n);
            counts.merge(n.name(), 1, Integer::sum);
        }
        counts.forEach((name, k) -> {
            if (k > 1) {
                d.add(what + " name '" + name + "' occurs " + k + " times in the mind");
            }
        });
        return out;
    }

    private static List<String> names(List<String> ids, MindGraph graph) {
        Function<String, String> name = id -> graph.node(id).map(MindGraph.Node::name).orElse(id);
        return ids.stream().map(name).toList();
    }

    private static void compareEdges(List<String> d, String codelet, String verb, List<String> declared, List<String> actual) {
        Set<String> missing = new LinkedHashSet<>(declared);
        actual.forEach(missing::remove);
        Set<String> extra = new LinkedHashSet<>(actual);
        declared.forEach(extra::remove);
        if (!missing.isEmpty()) {
            d.add("codelet '" + codelet + "' " + verb + " " + missing + " in the course but not in the mind");
        }
        if (!extra.isEmpty()) {
            d.add("codelet '" + codelet + "' " + verb + " " + extra + " in the mind but not in the course");
        }
    }

    private static String kind(MindGraph.NodeKind k) {
        return k == MindGraph.NodeKind.MEMORY_CONTAINER ? "memory container" : "memory object";
    }
}
