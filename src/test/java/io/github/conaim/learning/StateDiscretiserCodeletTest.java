package io.github.conaim.learning;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import org.junit.jupiter.api.Test;

class StateDiscretiserCodeletTest {

    @Test
    void writesTheSalienceSonarStateFromMetres() {
        Mind mind = Mind.stepped(100);
        MemoryObject salience = mind.createMemoryObject(AttentionPathway.SALIENCE_MAP,
                new double[] {0, 1, 2, 3, 4, 5, 6, 10});
        // range 2 m: central sonars 2..5 at 1.0, 0.6, 1.1, 0.2 m → 0.5, 0.3, 0.55, 0.1 → three near
        MemoryObject sonar = mind.createMemoryObject(GetSonarCodelet.OUTPUT,
                new double[] {2, 2, 1.0, 0.6, 1.1, 0.2, 2, 2});
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        StateDiscretiserCodelet c = new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SALIENCE_SONAR), 2.0);
        c.setSalienceMemoryName(AttentionPathway.SALIENCE_MAP);
        c.addInput(salience);
        c.addInput(sonar);
        c.addOutput(state);
        mind.insertCodelet(c, CyclePhase.LEARNING);
        mind.step();
        assertEquals(367_025 + 3 * 390_625, state.getI());
    }

    @Test
    void sonarModeNeedsOnlyTheSonar() {
        Mind mind = Mind.stepped(100);
        MemoryObject sonar = mind.createMemoryObject("sonarMO", new double[] {1, 0, 0, 0, 0, 0, 0, 0});
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        StateDiscretiserCodelet c = new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SONAR), 1.0);
        c.setSonarMemoryName("sonarMO");
        c.addInput(sonar);
        c.addOutput(state);
        mind.insertCodelet(c, CyclePhase.LEARNING);
        mind.step();
        assertEquals(4, state.getI());
    }

    @Test
    void aReaderAdaptsAnotherType() {
        Mind mind = Mind.stepped(100);
        MemoryObject salience = mind.createMemoryObject(AttentionPathway.SALIENCE_MAP,
                java.util.List.of(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0));
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        StateDiscretiserCodelet c = new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SALIENCE), 1.0);
        c.setSalienceMemoryName(AttentionPathway.SALIENCE_MAP);
        c.setSalienceReader(info -> ((java.util.List<?>) info).stream().mapToDouble(x -> (Double) x).toArray());
        c.addInput(salience);
        c.addOutput(state);
        mind.insertCodelet(c, CyclePhase.LEARNING);
        mind.step();
        assertEquals(4 * 78_125, state.getI());
    }

    @Test
    void errorsNameTheCodeletAndTheMemory() {
        Mind mind = Mind.stepped(100);
        MemoryObject salience = mind.createMemoryObject(AttentionPathway.SALIENCE_MAP, "not a map");
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        StateDiscretiserCodelet c = new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SALIENCE), 1.0);
        c.setSalienceMemoryName(AttentionPathway.SALIENCE_MAP);
        c.addInput(salience);
        c.addOutput(state);
        mind.insertCodelet(c, CyclePhase.LEARNING);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("'SALIENCE_MAP' holds a java.lang.String"), e.getCause().getMessage());
        salience.setI(new double[] {0, 0, Double.NaN, 0, 0, 0, 0, 0});
        e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("salience[2] is NaN"), e.getCause().getMessage());

        Mind m2 = Mind.stepped(100);
        StateDiscretiserCodelet needsSonar = new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SONAR), 1.0);
        needsSonar.addOutput(m2.createMemoryObject(LearnerCodelet.STATE_MEMORY));
        m2.insertCodelet(needsSonar, CyclePhase.LEARNING);
        e = assertThrows(CodeletFailedException.class, m2::step);
        assertTrue(e.getCause().getMessage().contains("'SONAR'"), e.getCause().getMessage());
        assertThrows(IllegalArgumentException.class, () -> new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SONAR), 0));
    }

    /** The salience map's name is the pathway's: a codelet not given it says which setter to call. */
    @Test
    void theSalienceMapsNameIsPassedIn() {
        Mind mind = Mind.stepped(100);
        mind.createMemoryObject(AttentionPathway.SALIENCE_MAP, new double[8]);
        StateDiscretiserCodelet c = new StateDiscretiserCodelet(new StateDiscretiser(StateMode.SALIENCE), 1.0);
        c.addOutput(mind.createMemoryObject(LearnerCodelet.STATE_MEMORY));
        mind.insertCodelet(c, CyclePhase.LEARNING);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("no memory name for it: call setSalienceMemoryName"),
                e.getCause().getMessage());
    }
}
