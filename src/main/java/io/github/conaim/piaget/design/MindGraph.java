package io.github.conaim.piaget.design;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.core.Mind;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Function;

/**
 * The codelet/memory graph of any {@link Mind}: its codelets in stepped order and its memories as
 * nodes; an edge memory &rarr; codelet for each input, codelet &rarr; memory for each output and
 * each broadcast. Memories are those of the mind's raw memory, in creation order, plus any a
 * codelet is wired to that the raw memory does not hold. Node ids are unique even when names
 * repeat, across codelets and memories (a second "X" becomes "X#2").
 */
public final class MindGraph {

    /** What a node is. */
    public enum NodeKind {
        /** A codelet. */
        CODELET,
        /** A memory object. */
        MEMORY_OBJECT,
        /** A memory container. */
        MEMORY_CONTAINER;

        /** @return whether this is a memory kind */
        public boolean isMemory() {
            return this != CODELET;
        }
    }

    /** How an edge connects a memory and a codelet. */
    public enum EdgeKind {
        /** memory &rarr; codelet: the codelet reads it. */
        INPUT,
        /** codelet &rarr; memory: the codelet writes it. */
        OUTPUT,
        /** codelet &rarr; memory: the codelet broadcasts to it. */
        BROADCAST
    }

    /**
     * A node.
     *
     * @param id    unique id: the name, with "#2", "#3"... for repeated names
     * @param name  the codelet's or memory's name
     * @param kind  codelet, memory object or memory container
     * @param phase a codelet's cycle phase, null for memories and when it cannot be known
     * @param index position among the codelets (stepped order) or among the memories
     */
    public record Node(String id, String name, NodeKind kind, CyclePhase phase, int index) {
    }

    /**
     * A directed edge.
     *
     * @param from the source node id
     * @param to   the target node id
     * @param kind input, output or broadcast
     */
    public record Edge(String from, String to, EdgeKind kind) {
    }

    private final List<Node> codelets;
    private final List<Node> memories;
    private final List<Edge> edges;
    private final Map<String, Node> byId = new HashMap<>();

    private MindGraph(List<Node> codelets, List<Node> memories, List<Edge> edges) {
        this.codelets = List.copyOf(codelets);
        this.memories = List.copyOf(memories);
        this.edges = List.copyOf(edges);
        this.codelets.forEach(n -> byId.put(n.id(), n));
        this.memories.forEach(n -> byId.put(n.id(), n));
    }

    /**
     * Reads a mind's graph, with phases from {@link CodeletPhases#of(Mind)}.
     *
     * @param mind the mind
     * @return its graph
     */
    public static MindGraph of(Mind mind) {
        return of(mind, CodeletPhases.of(mind));
    }

    /**
     * Reads a mind's graph.
     *
     * @param mind    the mind
     * @param phaseOf each codelet's phase (null where unknown)
     * @return its graph
     */
    public static MindGraph of(Mind mind, Function<Codelet, CyclePhase> phaseOf) {
        Objects.requireNonNull(mind, "mind");
        List<Codelet> order = mind.getSteppedOrder();
        Map<Memory, Node> memoryNodes = new IdentityHashMap<>();
        List<Node> memories = new ArrayList<>();
        Map<String, Integer> names = new HashMap<>(); // one namespace: ids are unique across kinds
        for (Memory m : mind.getRawMemory().getAllMemoryObjects()) {
            addMemory(m, memoryNodes, memories, names);
        }
        for (Codelet c : order) {
            for (List<Memory> list : List.of(c.getInputs(), c.getOutputs(), c.getBroadcast())) {
                list.forEach(m -> addMemory(m, memoryNodes, memories, names));
            }
        }
        List<Node> codelets = new ArrayList<>();
        List<Edge> edges = new ArrayList<>();
        for (Codelet c : order) {
            Node n = new Node(unique(c.getName(), names), c.getName(), NodeKind.CODELET,
                    phaseOf.apply(c), codelets.size());
            codelets.add(n);
            c.getInputs().forEach(m -> edges.add(new Edge(memoryNodes.get(m).id(), n.id(), EdgeKind.INPUT)));
            c.getOutputs().forEach(m -> edges.add(new Edge(n.id(), memoryNodes.get(m).id(), EdgeKind.OUTPUT)));
            c.getBroadcast().forEach(m -> edges.add(new Edge(n.id(), memoryNodes.get(m).id(), EdgeKind.BROADCAST)));
        }
        return new MindGraph(codelets, memories, edges);
    }

    private static void addMemory(Memory m, Map<Memory, Node> nodes, List<Node> list, Map<String, Integer> names) {
        if (m == null || nodes.containsKey(m)) {
            return;
        }
        String name = m.getName() == null ? "(unnamed memory)" : m.getName();
        NodeKind kind = m instanceof MemoryContainer ? NodeKind.MEMORY_CONTAINER : NodeKind.MEMORY_OBJECT;
        Node n = new Node(unique(name, names), name, kind, null, list.size());
        nodes.put(m, n);
        list.add(n);
    }

    private static String unique(String name, Map<String, Integer> seen) {
        int k = seen.merge(name, 1, Integer::sum);
        return k == 1 ? name : name + "#" + k;
    }

    /** @return the codelet nodes, in stepped order */
    public List<Node> codelets() {
        return codelets;
    }

    /** @return the memory nodes */
    public List<Node> memories() {
        return memories;
    }

    /** @return codelets then memories */
    public List<Node> nodes() {
        List<Node> all = new ArrayList<>(codelets);
        all.addAll(memories);
        return all;
    }

    /** @return every edge: per codelet in stepped order, its inputs, outputs, then broadcasts */
    public List<Edge> edges() {
        return edges;
    }

    /** @return the node with that id */
    public Optional<Node> node(String id) {
        return Optional.ofNullable(byId.get(id));
    }

    /** @return the ids of the memories codelet {@code id} reads, in wiring order */
    public List<String> inputsOf(String codeletId) {
        return edges.stream().filter(e -> e.kind() == EdgeKind.INPUT && e.to().equals(codeletId)).map(Edge::from).toList();
    }

    /** @return the ids of the memories codelet {@code id} writes, in wiring order */
    public List<String> outputsOf(String codeletId) {
        return targets(codeletId, EdgeKind.OUTPUT);
    }

    /** @return the ids of the memories codelet {@code id} broadcasts to, in wiring order */
    public List<String> broadcastsOf(String codeletId) {
        return targets(codeletId, EdgeKind.BROADCAST);
    }

    private List<String> targets(String codeletId, EdgeKind kind) {
        return edges.stream().filter(e -> e.kind() == kind && e.from().equals(codeletId)).map(Edge::to).toList();
    }

    /**
     * Whether an input edge reads the value of the previous cycle: every codelet writing the memory
     * runs at or after the reader in the stepped order (as the salience map codelet reads the
     * attentional map that decision making writes later in the cycle). Memories nobody writes, and
     * output edges, are never feedback.
     *
     * @param edge an edge of this graph
     * @return whether it is such a read
     */
    public boolean readsPreviousCycle(Edge edge) {
        if (edge.kind() != EdgeKind.INPUT) {
            return false;
        }
        int reader = byId.get(edge.to()).index();
        List<Integer> writers = edges.stream()
                .filter(e -> e.kind() != EdgeKind.INPUT && e.to().equals(edge.from()))
                .map(e -> byId.get(e.from()).index()).toList();
        return !writers.isEmpty() && writers.stream().allMatch(w -> w >= reader);
    }

    /** @return codelets grouped by phase in cycle order; unknown phases under the key null, last */
    public Map<CyclePhase, List<Node>> codeletsByPhase() {
        Map<CyclePhase, List<Node>> out = new LinkedHashMap<>();
        for (CyclePhase p : CyclePhase.values()) {
            for (Node n : codelets) {
                if (n.phase() == p) {
                    out.computeIfAbsent(p, k -> new ArrayList<>()).add(n);
                }
            }
        }
        for (Node n : codelets) {
            if (n.phase() == null) {
                out.computeIfAbsent(null, k -> new ArrayList<>()).add(n);
            }
        }
        return out;
    }

    @Override
    public String toString() {
        return "MindGraph[" + codelets.size() + " codelets, " + memories.size() + " memories, " + edges.size() + " edges]";
    }
}
