package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.ThesisAction;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The cycle's order and the end rule, on a mind of two logging codelets and a scripted body. */
class CycleDriverTest {

    /** Logs its name (and, in BEHAVIOR, the action it reads) each time it runs. */
    private static final class Logger extends Codelet {
        private final List<String> log;
        private final MemoryObject action;

        Logger(String name, List<String> log, MemoryObject action) {
            setName(name);
            this.log = log;
            this.action = action;
        }

        @Override
        public void accessMemoryObjects() {
        }

        @Override
        public void calculateActivation() {
        }

        @Override
        public void proc() {
            log.add(action == null ? getName() : getName() + "(" + action.getI() + ")");
        }
    }

    private static Mind mind(List<String> log, MemoryObject[] action) {
        Mind m = Mind.stepped(100);
        action[0] = m.createMemoryObject("ACTION");
        m.insertCodelet(new Logger("sense", log, null), CyclePhase.SENSING);
        m.insertCodelet(new Logger("behave", log, action[0]), CyclePhase.BEHAVIOR);
        return m;
    }

    @Test
    void aCollisionTerminatesAtThatStepAndTheLimitTruncatesOtherwise() {
        List<String> log = new ArrayList<>();
        MemoryObject[] a = new MemoryObject[1];
        EpisodeTest.ScriptedBody body = new EpisodeTest.ScriptedBody(3);
        CycleDriver d = CycleDriver.learning(mind(log, a), body, null, 10);
        d.begin(0);
        assertEquals(CycleDriver.End.NONE, d.cycle(CycleDriver.Hooks.NONE));
        assertEquals(CycleDriver.End.NONE, d.cycle(CycleDriver.Hooks.NONE));
        assertEquals(CycleDriver.End.TERMINATED, d.cycle(CycleDriver.Hooks.NONE));
        assertEquals(3, d.actions());
        assertEquals(3, d.cycles(), "no learner, no final cycle");
        assertEquals(3, body.steps);

        EpisodeTest.ScriptedBody free = new EpisodeTest.ScriptedBody(Integer.MAX_VALUE);
        CycleDriver t = CycleDriver.learning(mind(log, a), free, null, 2);
        t.begin(0);
        assertEquals(CycleDriver.End.NONE, t.cycle(CycleDriver.Hooks.NONE));
        assertEquals(CycleDriver.End.TRUNCATED, t.cycle(CycleDriver.Hooks.NONE));
        assertTrue(CycleDriver.End.TRUNCATED.over());
        assertFalse(CycleDriver.End.NONE.over());
    }

    @Test
    void anOutsideDecisionIsWrittenBetweenTheTwoPartsOfTheMindAndTheBodyStepsAfterIt() {
        List<String> log = new ArrayList<>();
        MemoryObject[] a = new MemoryObject[1];
        Mind m = mind(log, a);
        EpisodeTest.ScriptedBody body = new EpisodeTest.ScriptedBody(Integer.MAX_VALUE);
        CycleDriver d = CycleDriver.outside(m, body, a[0], 5);
        d.begin(0);
        d.toDecision();
        assertEquals(List.of("sense"), log, "the mind stops before BEHAVIOR");
        assertTrue(d.isAtDecision());
        List<String> hooks = new ArrayList<>();
        CycleDriver.Hooks h = new CycleDriver.Hooks() {
            @Override
            public void afterMind(int t) {
                hooks.add("m" + t + "@" + body.steps);
            }

            @Override
            public void afterBody(int t) {
                hooks.add("b" + t + "@" + body.steps);
            }
        };
        assertEquals(CycleDriver.End.NONE, d.complete(ThesisAction.TURN_LEFT, h));
        assertEquals(List.of("sense", "behave(TURN_LEFT)"), log);
        assertEquals(List.of("m0@0", "b0@1"), hooks);
        assertEquals(100, m.getClock().millis(), "one whole mind cycle");
        assertThrows(IllegalStateException.class, () -> d.cycle(CycleDriver.Hooks.NONE));
        d.toDecision();
        d.abandon();
        assertEquals(List.of("sense", "behave(TURN_LEFT)", "sense", "behave(null)"), log);
        assertEquals(1, body.steps, "abandoning does not step the body");
        d.abandon(); // nothing open: no effect
        assertEquals(4, log.size());
    }

    @Test
    void aMindAloneNeverEnds() {
        List<String> log = new ArrayList<>();
        MemoryObject[] a = new MemoryObject[1];
        CycleDriver d = CycleDriver.learning(mind(log, a), null, null, 1);
        d.begin(0);
        for (int i = 0; i < 3; i++) {
            assertEquals(CycleDriver.End.NONE, d.cycle(CycleDriver.Hooks.NONE));
        }
        assertEquals(3, d.cycles());
        assertThrows(IllegalArgumentException.class, () -> CycleDriver.learning(new Mind(), null, null, 0));
    }
}
