package io.github.conaim.attention.pioneer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.core.Mind;
import io.github.conaim.robot.replay.ReplayOutsideCommunication;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;

/** The touch and hearing maps in the combined map. */
class TouchHearingAttentionTest {

    private static SimOutsideCommunication beepingBody() {
        // robot facing +x, a source 1 m to its left beeping from t = 100 ms
        return SimOutsideCommunication.of(new SceneLoader().parse("""
                {"name": "beep", "walls": [],
                 "robots": [{"name": "a", "controller": "attentive", "pose": [0, 0, 0]}],
                 "sounds": [{"position": [0, 1], "schedule": {"startMs": 100, "durationMs": 1000}}]}
                """, "beep.json"));
    }

    @Test
    void offIsTheThesisPathway() {
        Mind mind = Mind.stepped(100);
        TouchHearingAttention a = TouchHearingAttention.install(mind, beepingBody(), AttentionParameters.DEFAULTS,
                TouchHearingAttention.Options.OFF);
        assertNull(a.getTouchMemory());
        assertNull(a.getHearingMemory());
        assertArrayEquals(new double[] {1, 1}, (double[]) a.pathway().getWeightsMemory().getI());
    }

    @Test
    void theCombinedMapIsTheWeightedSumOfAllFourMaps() {
        SimOutsideCommunication body = beepingBody();
        Mind mind = Mind.stepped(100);
        TouchHearingAttention a = TouchHearingAttention.install(mind, body, AttentionParameters.DEFAULTS,
                TouchHearingAttention.Options.BOTH.withWeights(2.0, 3.0));
        assertArrayEquals(new double[] {1, 1, 2, 3}, (double[]) a.pathway().getWeightsMemory().getI());
        body.step();
        mind.step();
        body.step();
        mind.step();
        TimedMap h = a.hearing();
        double[] expected = new double[8];
        expected[1] = 1.0; // 1 m to the left: +50° (see TouchHearingFeatureMapsTest)
        assertArrayEquals(expected, h.toArray(), 0.0);
        assertArrayEquals(new double[8], a.touch().toArray(), 0.0, "nothing touched");
        double[] f1 = a.pathway().direction().toArray();
        double[] f2 = a.pathway().distance().toArray();
        double[] c = a.pathway().combined().toArray();
        for (int n = 0; n < 8; n++) {
            assertEquals(f1[n] + f2[n] + 3.0 * expected[n], c[n], 1e-12, "index " + n);
        }
        // empty world: F1 and F2 are flat, so the sound wins
        assertEquals(1, a.pathway().winner());
    }

    @Test
    void aBodyWithoutTouchOrHearingIsRefused() {
        ReplayOutsideCommunication replay = new ReplayOutsideCommunication(new java.io.BufferedReader(new java.io.StringReader("")), "empty.jsonl");
        assertThrows(IllegalArgumentException.class, () -> TouchHearingAttention.install(Mind.stepped(100), replay,
                AttentionParameters.DEFAULTS, TouchHearingAttention.Options.BOTH));
    }
}
