package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** requireInput / requireOutput: one message for a missing memory, and no CST-style disabling. */
class RequireMemoryTest {

    /** Exposes the protected helpers. */
    static final class Needy extends Codelet {
        Needy() {
            setName("Needy");
        }

        Memory in(String n) {
            return requireInput(n);
        }

        Memory out(String n) {
            return requireOutput(n);
        }

        MemoryContainer container(String n) {
            return requireInput(n, MemoryContainer.class);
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
    void aPresentMemoryIsReturnedIgnoringCase() {
        Needy c = new Needy();
        MemoryObject a = new MemoryObject("A", SystemClock.INSTANCE);
        MemoryObject b = new MemoryObject("B", SystemClock.INSTANCE);
        c.addInput(a);
        c.addOutput(b);
        assertSame(a, c.in("a"));
        assertSame(b, c.out("B"));
    }

    @Test
    void aMissingMemoryIsOneMessageAndDoesNotDisableTheCodelet() {
        Needy c = new Needy();
        IllegalStateException in = assertThrows(IllegalStateException.class, () -> c.in("SONAR"));
        assertEquals("codelet 'Needy' needs an input memory named 'SONAR'", in.getMessage());
        IllegalStateException out = assertThrows(IllegalStateException.class, () -> c.out("STATE"));
        assertEquals("codelet 'Needy' needs an output memory named 'STATE'", out.getMessage());
        assertTrue(c.getEnabled(), "unlike getInput(type, index), a required lookup does not disable");
    }

    @Test
    void aMemoryOfAnotherKindIsNamedWithWhatItIs() {
        Needy c = new Needy();
        c.addInput(new MemoryObject("WheelsContainer", SystemClock.INSTANCE));
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> c.container("WheelsContainer"));
        assertEquals("codelet 'Needy' needs an input memory named 'WheelsContainer' (a MemoryContainer), got a"
                + " MemoryObject", e.getMessage());
    }
}
