package io.github.conaim.piaget.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.List;
import org.junit.jupiter.api.Test;

class MindGraphTest {

    /** A real codelet that is not a DeclaredCodelet: the extractor must read any mind. */
    static final class Plain extends Codelet {
        Plain(String name) {
            setName(name);
        }

        @Override
        public void accessMemoryObjects() {
        }

        @Override
        public void calculateActivation() {
        }

        @Override
        public void proc() {
        }
    }

    @Test
    void readsCodeletsInSteppedOrderAndTheirWiring() {
        Mind mind = Mind.stepped(100);
        MemoryObject a = mind.createMemoryObject("A");
        MemoryObject b = mind.createMemoryObject("B");
        MemoryContainer wheels = mind.createMemoryContainer("Wheels");
        MemoryObject outside = new MemoryObject(); // wired, but not in the raw memory
        outside.setName("Outside");
        Plain motor = new Plain("motor");
        motor.addInput(wheels);
        Plain reader = new Plain("reader");
        reader.addOutput(a);
        reader.addBroadcast(outside);
        Plain think = new Plain("think");
        think.addInput(a);
        think.addInput(b);
        think.addOutput(wheels);
        think.addOutput(b);
        // inserted out of order: the stepped order is by phase
        mind.insertCodelet(motor, CyclePhase.MOTOR);
        mind.insertCodelet(think, CyclePhase.LEARNING);
        mind.insertCodelet(reader, CyclePhase.SENSING);

        MindGraph g = MindGraph.of(mind);
        assertEquals(List.of("reader", "think", "motor"), g.codelets().stream().map(MindGraph.Node::name).toList());
        assertEquals(List.of("A", "B", "Wheels", "Outside"), g.memories().stream().map(MindGraph.Node::name).toList());
        assertEquals(MindGraph.NodeKind.MEMORY_CONTAINER, g.node("Wheels").orElseThrow().kind());
        assertEquals(MindGraph.NodeKind.MEMORY_OBJECT, g.node("Outside").orElseThrow().kind());
        assertEquals(List.of("A", "B"), g.inputsOf("think"));
        assertEquals(List.of("Wheels", "B"), g.outputsOf("think"));
        assertEquals(List.of("Outside"), g.broadcastsOf("reader"));
        assertEquals(List.of("A"), g.outputsOf("reader"));
        assertEquals(1 + 1 + 2 + 2 + 1, g.edges().size());
        // without Mind.getPhase in the core, the phase of a codelet that is not declared is unknown
        CyclePhase expected = CyclePhase.LEARNING;
        assertEquals(expected, g.node("think").orElseThrow().phase());
    }

    @Test
    void previousCycleReadsAreThoseWhoseEveryWriterRunsAtOrAfterTheReader() {
        Mind mind = Mind.stepped(100);
        MemoryObject m = mind.createMemoryObject("M");
        MemoryObject l = mind.createMemoryObject("L");
        MemoryObject given = mind.createMemoryObject("W");
        DeclaredCodelet salience = new DeclaredCodelet("salience", CyclePhase.ATTENTION, ConaimModule.SALIENCE_MAP);
        salience.addInput(m);
        salience.addInput(given);
        salience.addOutput(l);
        DeclaredCodelet decision = new DeclaredCodelet("decision", CyclePhase.ATTENTION, ConaimModule.DECISION_MAKING);
        decision.addInput(l);
        decision.addOutput(m);
        DeclaredCodelet self = new DeclaredCodelet("self", CyclePhase.LEARNING, ConaimModule.LEARNER);
        self.addInput(l);
        self.addOutput(l); // reads what an earlier codelet wrote this cycle, then rewrites it
        mind.insertCodelet(salience, CyclePhase.ATTENTION);
        mind.insertCodelet(decision, CyclePhase.ATTENTION);
        mind.insertCodelet(self, CyclePhase.LEARNING);
        MindGraph g = MindGraph.of(mind);
        assertTrue(g.readsPreviousCycle(new MindGraph.Edge("M", "salience", MindGraph.EdgeKind.INPUT)));
        assertFalse(g.readsPreviousCycle(new MindGraph.Edge("W", "salience", MindGraph.EdgeKind.INPUT)));
        assertFalse(g.readsPreviousCycle(new MindGraph.Edge("L", "decision", MindGraph.EdgeKind.INPUT)));
        assertFalse(g.readsPreviousCycle(new MindGraph.Edge("L", "self", MindGraph.EdgeKind.INPUT)));
        assertFalse(g.readsPreviousCycle(new MindGraph.Edge("decision", "M", MindGraph.EdgeKind.OUTPUT)));
        assertEquals(CyclePhase.ATTENTION, g.node("decision").orElseThrow().phase());
    }

    @Test
    void repeatedNamesGetDistinctIds() {
        Mind mind = Mind.stepped(100);
        MemoryObject x1 = mind.createMemoryObject("X");
        MemoryObject x2 = mind.createMemoryObject("X");
        Plain c = new Plain("X"); // same name as the memories
        c.addInput(x1);
        c.addOutput(x2);
        mind.insertCodelet(c, CyclePhase.PERCEPTION);
        MindGraph g = MindGraph.of(mind);
        assertEquals(List.of("X", "X#2"), g.memories().stream().map(MindGraph.Node::id).toList());
        assertEquals("X#3", g.codelets().get(0).id());
        assertEquals(List.of("X"), g.inputsOf("X#3"));
        assertEquals(List.of("X#2"), g.outputsOf("X#3"));
        assertNull(g.node("X#4").orElse(null));
    }
}
