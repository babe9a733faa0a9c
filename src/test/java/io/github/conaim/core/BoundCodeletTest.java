package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class BoundCodeletTest {

    /** Doubles its input into its output: memories bound by the constructor, only proc written. */
    static final class Doubler extends BoundCodelet {
        private final Memory in;
        private final Memory out;

        Doubler(Memory in, Memory out) {
            this.in = in;
            this.out = out;
        }

        @Override
        public void proc() {
            out.setI(2 * (Integer) in.getI());
        }
    }

    @Test
    void aBoundCodeletRunsItsProcEveryCycleWithItsActivationAsSet() throws Exception {
        Mind mind = Mind.stepped(100);
        MemoryObject in = mind.createMemoryObject("IN", 3);
        MemoryObject out = mind.createMemoryObject("OUT", 0);
        Doubler d = new Doubler(in, out);
        d.setActivation(0.25);
        mind.insertCodelet(d, CyclePhase.PERCEPTION);
        mind.step();
        assertEquals(6, out.getI());
        in.setI(5);
        mind.step();
        assertEquals(10, out.getI());
        assertEquals(0.25, d.getActivation(), 0.0, "calculateActivation leaves it alone");
    }
}
