package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.core.Mind;
import io.github.conaim.core.SimulatedClock;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import org.junit.jupiter.api.Test;

/** The library's own guards: what the command line checks, the API checks too. */
class LibraryGuardsTest {

    @Test
    void aContainersObserversAreToldOutsideItsMonitor() {
        Mind mind = Mind.stepped(100);
        MemoryContainer c = mind.createMemoryContainer("C");
        List<Boolean> held = new ArrayList<>();
        c.addMemoryObserver(() -> held.add(Thread.holdsLock(c)));
        c.setI("a");
        c.setI("b", 0.5, "slot");
        c.setI("c", 0);
        c.setI("d", 0.1, 0);
        assertEquals(List.of(false, false, false, false), held);
    }

    @Test
    void aContainerCannotContainItself() {
        Mind mind = Mind.stepped(100);
        MemoryContainer a = mind.createMemoryContainer("A");
        MemoryContainer b = mind.createMemoryContainer("B");
        assertEquals("container 'A' cannot contain itself",
                assertThrows(IllegalArgumentException.class, () -> a.add(a)).getMessage());
        b.add(a);
        assertEquals("container 'A' cannot contain container 'B', which contains it",
                assertThrows(IllegalArgumentException.class, () -> a.add(b)).getMessage());
        assertEquals(0, a.size());
    }

    @Test
    void clocksRefuseToOverflow() {
        SimulatedClock clock = new SimulatedClock(Long.MAX_VALUE - 10);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> clock.advance(11)).getMessage()
                .contains("would overflow"));
        assertEquals(Long.MAX_VALUE - 10, clock.millis());
        Mind mind = Mind.stepped(Long.MAX_VALUE);
        mind.step();
        assertThrows(IllegalArgumentException.class, mind::step);
        assertTrue(mind.getClock().millis() >= 0, "never negative time");
    }

    @Test
    void nullArgumentsAreNamed() {
        assertEquals("name", assertThrows(NullPointerException.class, () -> new SceneLoader().loadStandard(null))
                .getMessage());
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        assertEquals("start", assertThrows(NullPointerException.class, () -> body.reset(null, 1)).getMessage());
    }

    @Test
    void aQTableTooLargeForThisJvmIsRefusedNamingTau() {
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE);
        AgentSpec.Learner l = spec.learner();
        AgentSpec big = spec.withLearner(new AgentSpec.Learner(l.semantics(), l.cst(), l.alpha(), l.gamma(), 12,
                l.lambda(), l.salienceScaling()));
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        String m = assertThrows(IllegalArgumentException.class, () -> LearningAgent.build(big, body, 1)).getMessage();
        assertTrue(m.startsWith("field 'tau' = 12: a Q table of 429981696 states"), m);
    }

    @Test
    void aMindWhoseCodeletOutlivedShutDownRefusesToStep() throws Exception {
        Mind mind = Mind.stepped(100);
        CountDownLatch inProc = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        Codelet stuck = new Codelet() {
            @Override
            public void accessMemoryObjects() {
            }

            @Override
            public void calculateActivation() {
            }

            @Override
            public void proc() {
                inProc.countDown();
                while (release.getCount() > 0) {
                    try {
                        release.await();
                    } catch (InterruptedException e) {
                        // deaf to the shutdown, as a stuck codelet is
                    }
                }
            }
        };
        stuck.setName("stuck");
        mind.insertCodelet(stuck, CyclePhase.BEHAVIOR);
        mind.start();
        inProc.await();
        assertFalse(mind.shutDown());
        assertTrue(mind.isRunning(), "a codelet still runs");
        String m = assertThrows(IllegalStateException.class, mind::step).getMessage();
        assertTrue(m.startsWith("codelet 'stuck' of the threaded mode is still running after shutDown()"), m);
        // start() is refused as step() is: the stuck proc() would otherwise run twice at once
        m = assertThrows(IllegalStateException.class, mind::start).getMessage();
        assertTrue(m.startsWith("codelet 'stuck' of the threaded mode is still running after shutDown()")
                && m.endsWith("before starting again"), m);
        release.countDown();
        assertTrue(stuck.join(60_000));
        assertFalse(mind.isRunning());
        mind.step();
    }
}
