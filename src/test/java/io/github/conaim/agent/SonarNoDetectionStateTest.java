package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sensory.pioneer.ReadingConvention;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;

/**
 * The group's code's sonar with nothing in range ({@link ReadingConvention.SonarNoDetection#ZERO})
 * reaches a non-attentive agent's sonar state: a sonar that sees nothing reads 0, the level of
 * "touching", while the body's readings stay as measured.
 */
class SonarNoDetectionStateTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");

    private static Environment.Observation start(ReadingConvention.SonarNoDetection rule) {
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE)
                .withAttention(AttentionParameters.DEFAULTS.withReadings(ReadingConvention.SPEC.withSonar(rule)));
        return LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(10).reset(3L)
                .observation();
    }

    @Test
    void nothingInRangeReadsZeroInTheState() {
        Environment.Observation range = start(ReadingConvention.SonarNoDetection.RANGE);
        Environment.Observation zero = start(ReadingConvention.SonarNoDetection.ZERO);
        assertArrayEquals(range.sonar(), zero.sonar(), 0.0); // the same start, the body's readings unchanged
        double[] normalised = range.sonar().clone(); // sonar range 1 m: metres are the normalised readings
        boolean nothing = false;
        for (int i = 0; i < normalised.length; i++) {
            if (normalised[i] >= 1.0) {
                normalised[i] = 0.0;
                nothing = true;
            }
        }
        assertTrue(nothing, "some sonar sees nothing at the start: " + java.util.Arrays.toString(range.sonar()));
        StateDiscretiser d = new StateDiscretiser(StateMode.SONAR);
        assertEquals(d.encode(null, range.sonar()), range.state());
        assertEquals(d.encode(null, normalised), zero.state());
        assertNotEquals(range.state(), zero.state());
    }

    @Test
    void theRuleIsReadBackAndKeptForANonAttentiveAgent() {
        double[] out = new double[3];
        assertArrayEquals(new double[] {0.3, 0.0, 0.0}, ReadingConvention.SPEC.withSonar(
                ReadingConvention.SonarNoDetection.ZERO).sonar(new double[] {0.3, 1.0, 1.2}, 1.0, out), 0.0);
        assertArrayEquals(new double[] {0.3, 1.0, 1.2}, ReadingConvention.SPEC.sonar(new double[] {0.3, 1.0, 1.2}, 1.0,
                out), 0.0);
    }
}
