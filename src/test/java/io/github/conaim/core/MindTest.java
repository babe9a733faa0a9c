package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** Memory creation, insertion and the codelet and memory groups. */
class MindTest {

    @Test
    void defaultMindIsOnTheSystemClockWithTheCstCyclePeriod() {
        Mind mind = new Mind();
        assertSame(SystemClock.INSTANCE, mind.getClock());
        assertEquals(100L, mind.getCyclePeriodMs());
        assertSame(mind.getClock(), mind.getRawMemory().getClock());
        assertThrows(IllegalArgumentException.class, () -> new Mind(new SimulatedClock(), -1));
        assertThrows(NullPointerException.class, () -> new Mind(null, 100));
    }

    @Test
    void createdMemoriesAreRegisteredAndTimestampedByTheMindsClock() {
        Mind mind = Mind.stepped(100);
        MemoryObject a = mind.createMemoryObject("A", 1);
        MemoryObject b = mind.createMemoryObject("B");
        MemoryContainer c = mind.createMemoryContainer("C");
        assertEquals(List.of(a, b, c), mind.getRawMemory().getAllMemoryObjects());
        assertEquals(0L, a.getTimestamp());
        mind.step();
        b.setI(2);
        assertEquals(100L, b.getTimestamp());
        assertEquals("C", c.getName());
    }

    @Test
    void insertingACodeletPutsItInTheCodeRackOnce() {
        Mind mind = Mind.stepped(100);
        Probe p = new Probe("p");
        assertSame(p, mind.insertCodelet(p));
        mind.insertCodelet(p);
        assertEquals(List.of(p), mind.getCodeRack().getAllCodelets());
        mind.removeCodelet(p);
        assertTrue(mind.getCodeRack().getAllCodelets().isEmpty());
        assertTrue(mind.getSteppedOrder().isEmpty());
        assertThrows(NullPointerException.class, () -> mind.insertCodelet(null, CyclePhase.SENSING));
        assertThrows(NullPointerException.class, () -> mind.insertCodelet(p, (CyclePhase) null));
    }

    @Test
    void codeletGroups() {
        Mind mind = Mind.stepped(100);
        mind.createCodeletGroup("Perception");
        mind.createCodeletGroup("Perception"); // no effect when present
        Probe a = new Probe("a");
        Probe b = new Probe("b");
        Probe c = new Probe("c");
        mind.insertCodelet(a, "Perception");
        mind.insertCodelet(b, "Motor"); // created on demand
        mind.insertCodelet(c, CyclePhase.MOTOR, "Motor");
        mind.registerCodelet(a, "Motor");
        mind.registerCodelet(a, "Motor"); // once per group
        assertEquals(List.of(a), mind.getCodeletGroupList("Perception"));
        assertEquals(List.of(b, c, a), mind.getCodeletGroupList("Motor"));
        assertTrue(mind.getCodeletGroupList("none").isEmpty());
        assertEquals(2, mind.getCodeletGroupsNumber());
        Map<String, List<Codelet>> groups = mind.getCodeletGroups();
        assertEquals(List.of("Perception", "Motor"), List.copyOf(groups.keySet()));
        assertThrows(UnsupportedOperationException.class, () -> groups.put("x", List.of()));
        mind.getCodeletGroupList("Motor").clear();
        assertEquals(3, mind.getCodeletGroupList("Motor").size(), "the list handed out is a copy");
        assertEquals(CyclePhase.MOTOR, mind.getPhase(c));
        mind.removeCodelet(a);
        assertTrue(mind.getCodeletGroupList("Perception").isEmpty());
        assertEquals(List.of(b, c), mind.getCodeletGroupList("Motor"));
    }

    @Test
    void insertingIntoAGroupKeepsADeclaredPhase() {
        Mind mind = Mind.stepped(100);
        Probe p = new Probe("p");
        mind.insertCodelet(p, CyclePhase.SENSING);
        mind.insertCodelet(p, "Sensors");
        assertEquals(CyclePhase.SENSING, mind.getPhase(p));
        assertNull(mind.getPhase(new Probe("stranger")));
    }

    @Test
    void memoryGroups() {
        Mind mind = Mind.stepped(100);
        mind.createMemoryGroup("Sensory");
        MemoryObject sonar = mind.createMemoryObject("Sonar", new double[8]);
        MemoryObject laser = mind.createMemoryObject("LASER");
        MemoryObject sonar2 = mind.createMemoryObject("SONAR");
        mind.registerMemory(laser, "Sensory");
        mind.registerMemory("sonar", "Sensory"); // by name, ignoring case, every match
        mind.registerMemory(laser, "Sensory"); // once per group
        assertEquals(List.of(laser, sonar, sonar2), mind.getMemoryGroupList("Sensory"));
        mind.registerMemory("ghost", "Sensory"); // as CST: nothing registered, a warning logged
        assertEquals(3, mind.getMemoryGroupList("Sensory").size());
        mind.setStrict(true);
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> mind.registerMemory("ghost", "Sensory"));
        assertTrue(e.getMessage().contains("ghost"), e.getMessage());
        mind.registerMemory(sonar, "Other");
        assertEquals(2, mind.getMemoryGroupsNumber());
        assertEquals(List.of(sonar), mind.getMemoryGroups().get("Other"));
        assertTrue(mind.getMemoryGroupList("none").isEmpty());
        mind.getMemoryGroupList("Sensory").clear();
        assertEquals(3, mind.getMemoryGroupList("Sensory").size());
    }
}
