package io.github.conaim.attention;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sensory.TimedMap;
import org.junit.jupiter.api.Test;

/** L = C ⊙ M, and the cycle order L(t) = C(t) ⊙ M(t−1) when the decision maker follows in the same phase. */
class SalienceMapCodeletTest {

    @Test
    void salienceIsThePointwiseProductAndAnEmptyAttentionalMapCountsAsOnes() {
        Mind mind = Mind.stepped(100);
        MemoryObject c = mind.createMemoryObject("C");
        MemoryObject m = mind.createMemoryObject("M");
        MemoryObject l = mind.createMemoryObject("L");
        mind.insertCodelet(new SalienceMapCodelet(c, m, l, 3), CyclePhase.ATTENTION);
        mind.step();
        assertNull(l.getI()); // no combined map yet
        c.setI(new TimedMap(new double[] {0.5, 2.0, 1.0}, 0));
        mind.step();
        assertArrayEquals(new double[] {0.5, 2.0, 1.0}, ((TimedMap) l.getI()).toArray(), 0.0);
        m.setI(new TimedMap(new double[] {2.0, 0.25, 0.0}, 0));
        mind.step();
        assertArrayEquals(new double[] {1.0, 0.5, 0.0}, ((TimedMap) l.getI()).toArray(), 0.0);
        assertEquals(200L, ((TimedMap) l.getI()).getTimestamp());
    }

    @Test
    void salienceUsesTheAttentionalMapOfThePreviousCycle() {
        Mind mind = Mind.stepped(100);
        MemoryObject c = mind.createMemoryObject("C", new TimedMap(new double[] {0.2, 0.2, 0.9, 0.2}, 0));
        MemoryObject m = mind.createMemoryObject("M", TimedMap.filled(4, 1.0, 0));
        MemoryObject l = mind.createMemoryObject("L");
        MemoryObject ws = mind.createMemoryObject("W");
        mind.insertCodelet(new SalienceMapCodelet(c, m, l, 4), CyclePhase.ATTENTION);
        mind.insertCodelet(new DecisionMakingCodelet(l, m, ws, mind.createMemoryObject("X"),
                new ExponentialInhibitionOfReturn(), 4), CyclePhase.ATTENTION);
        mind.stepAt(0); // winner 2 at 0
        mind.stepAt(2300);
        TimedMap m2300 = (TimedMap) m.getI();
        double k300 = Math.exp(-0.3) - Math.exp(-3.0);
        assertEquals(1 + k300, m2300.get(2), 1e-12);
        mind.stepAt(2400);
        // L(2400) = C ⊙ M(2300), not C ⊙ M(2400)
        assertEquals(0.9 * (1 + k300), ((TimedMap) l.getI()).get(2), 1e-12);
        double k400 = Math.exp(-0.4) - Math.exp(-4.0);
        assertEquals(1 + k400, ((TimedMap) m.getI()).get(2), 1e-12);
    }
}
