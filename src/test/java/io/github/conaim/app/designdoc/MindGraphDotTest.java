package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Mind;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

class MindGraphDotTest {

    private static final String Q = "\"((?:[^\"\\\\]|\\\\.)*)\"";
    private static final Pattern NODE = Pattern.compile("^\\s*" + Q + " \\[(.*)\\];$");
    private static final Pattern EDGE = Pattern.compile("^\\s*" + Q + " -> " + Q + "( \\[(.*)\\])?;$");

    /** Braces outside quoted strings balance and never go negative. */
    static void assertBalanced(String dot) {
        int depth = 0;
        boolean quoted = false;
        for (int i = 0; i < dot.length(); i++) {
            char c = dot.charAt(i);
            if (quoted) {
                if (c == '\\') {
                    i++;
                } else if (c == '"') {
                    quoted = false;
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == '{') {
                depth++;
            } else if (c == '}') {
                depth--;
                assertTrue(depth >= 0, "a '}' closes nothing at offset " + i);
            }
        }
        assertEquals(0, depth, "unbalanced braces");
        assertTrue(!quoted, "an unterminated string");
    }

    /** @return node id to its attribute text; fails on a node declared twice */
    static Map<String, String> nodes(String dot) {
        Map<String, String> out = new LinkedHashMap<>();
        for (String line : dot.split("\n")) {
            Matcher m = NODE.matcher(line);
            if (m.matches()) {
                String id = unescape(m.group(1));
                assertTrue(out.put(id, m.group(2)) == null, "node declared twice: " + id);
            }
        }
        return out;
    }

    static List<String[]> edges(String dot) {
        List<String[]> out = new ArrayList<>();
        for (String line : dot.split("\n")) {
            Matcher m = EDGE.matcher(line);
            if (m.matches()) {
                out.add(new String[] {unescape(m.group(1)), unescape(m.group(2)), m.group(4) == null ? "" : m.group(4)});
            }
        }
        return out;
    }

    private static String unescape(String s) {
        return s.replace("\\\"", "\"").replace("\\\\", "\\");
    }

    @Test
    void everyDesignGivesWellFormedDotWhoseEdgesReferenceDeclaredNodes() {
        for (ExperimentDesign d : ThesisDesigns.all()) {
            MindGraph g = d.graph();
            String dot = MindGraphDot.render(g, d.id() + ": " + d.title());
            assertTrue(dot.startsWith("digraph \"" + d.id() + ": "), d.id());
            assertBalanced(dot);
            Map<String, String> nodes = nodes(dot);
            assertEquals(g.codelets().size() + g.memories().size(), nodes.size(), d.id());
            List<String[]> edges = edges(dot);
            assertEquals(g.edges().size(), edges.size(), d.id());
            for (String[] e : edges) {
                assertTrue(nodes.containsKey(e[0]) && nodes.containsKey(e[1]), d.id() + ": " + e[0] + " -> " + e[1]);
            }
            for (MindGraph.Node n : g.codelets()) {
                assertTrue(nodes.get(n.id()).startsWith("shape=box"), n.id());
            }
            for (MindGraph.Node n : g.memories()) {
                String shape = n.kind() == MindGraph.NodeKind.MEMORY_CONTAINER ? "shape=doubleoctagon" : "shape=ellipse";
                assertTrue(nodes.get(n.id()).startsWith(shape), n.id());
            }
            // one cluster per phase the course uses
            long clusters = dot.lines().filter(l -> l.trim().startsWith("subgraph \"cluster_")).count();
            assertEquals(d.course().byPhase().size(), clusters, d.id());
        }
    }

    @Test
    void theAttentionalMapReadIsMarkedAsThePreviousCycles() {
        String dot = MindGraphDot.render(ThesisDesigns.exp02().graph(), "x");
        List<String[]> back = edges(dot).stream().filter(e -> e[2].contains("constraint=false")).toList();
        assertEquals(1, back.size());
        assertEquals(ThesisDesigns.ATTENTIONAL_MAP_MO, back.get(0)[0]);
        assertEquals(ThesisDesigns.SALIENCE, back.get(0)[1]);
        assertTrue(back.get(0)[2].contains("style=dashed"));
    }

    @Test
    void clustersFollowTheCyclePhasesInOrder() {
        String dot = MindGraphDot.render(ThesisDesigns.exp02().graph(), "");
        assertTrue(dot.startsWith("digraph \"mind\" {"));
        List<String> order = new ArrayList<>();
        for (String l : dot.split("\n")) {
            if (l.trim().startsWith("label=\"")) {
                order.add(l.trim().substring(7, l.trim().indexOf('"', 7)));
            }
        }
        assertEquals(List.of("SENSING", "PERCEPTION", "ATTENTION", "LEARNING", "BEHAVIOR", "MOTOR"), order);
        // the feature weights, written by nobody, sit with their reader
        int attention = dot.indexOf("cluster_2_ATTENTION");
        int weights = dot.indexOf("\"" + ThesisDesigns.WEIGHTS_MO + "\" [");
        int learning = dot.indexOf("cluster_3_LEARNING");
        assertTrue(attention < weights && weights < learning, dot);
    }

    @Test
    void quotesAndBackslashesInNamesAreEscaped() {
        Mind mind = Mind.stepped(100);
        DeclaredCodelet c = new DeclaredCodelet("say \"hi\" \\ {x}", CyclePhase.SENSING, ConaimModule.SENSORS);
        c.addOutput(mind.createMemoryObject("m{"));
        mind.insertCodelet(c, CyclePhase.SENSING);
        String dot = MindGraphDot.render(MindGraph.of(mind), "t \"q\"");
        assertBalanced(dot);
        Set<String> ids = new HashSet<>(nodes(dot).keySet());
        assertEquals(Set.of("say \"hi\" \\ {x}", "m{"), ids);
        assertEquals(1, edges(dot).size());
    }
}
