package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class MindSplitCycleTest {

    /** A codelet that logs its name and the mind's time when it runs. */
    private static final class Logging extends Codelet {
        private final List<String> log;

        Logging(String name, List<String> log) {
            this.log = log;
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
            log.add(getName() + "@" + getMindClock().millis());
        }
    }

    private static Mind mind(List<String> log) {
        Mind m = Mind.stepped(100);
        m.insertCodelet(new Logging("motor", log), CyclePhase.MOTOR);
        m.insertCodelet(new Logging("sense", log), CyclePhase.SENSING);
        m.insertCodelet(new Logging("behave", log), CyclePhase.BEHAVIOR);
        m.insertCodelet(new Logging("learn", log), CyclePhase.LEARNING);
        return m;
    }

    @Test
    void aSplitCycleRunsWhatAStepRunsInTheSameOrderAndAdvancesTheClockOnce() {
        List<String> stepped = new ArrayList<>();
        Mind a = mind(stepped);
        a.step();
        a.step();
        List<String> split = new ArrayList<>();
        Mind b = mind(split);
        for (int k = 0; k < 2; k++) {
            b.stepUntil(CyclePhase.BEHAVIOR);
            assertTrue(b.isCycleOpen());
            assertEquals(k * 100L, b.getClock().millis(), "the clock waits for the second half");
            assertEquals(List.of("sense@" + k * 100, "learn@" + k * 100), split.subList(4 * k, split.size()));
            b.finishStep();
            assertFalse(b.isCycleOpen());
        }
        assertEquals(List.of("sense@0", "learn@0", "behave@0", "motor@0", "sense@100", "learn@100", "behave@100",
                "motor@100"), stepped);
        assertEquals(stepped, split);
        assertEquals(200L, b.getClock().millis());
        assertEquals(2, b.getCycleCount());
    }

    @Test
    void theHalvesMustAlternate() {
        Mind m = mind(new ArrayList<>());
        assertThrows(IllegalStateException.class, m::finishStep);
        m.stepUntil(CyclePhase.MOTOR);
        assertThrows(IllegalStateException.class, m::step);
        assertThrows(IllegalStateException.class, () -> m.stepUntil(CyclePhase.BEHAVIOR));
        m.finishStep();
        m.step();
        assertEquals(200L, m.getClock().millis());
    }
}
