package io.github.conaim.sensory.pioneer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.BumperReading;
import io.github.conaim.sensory.TimedMap;
import org.junit.jupiter.api.Test;

/** The touch and hearing feature maps computed by hand. */
class TouchHearingFeatureMapsTest {

    private static final TouchHearingFeatureParameters P = TouchHearingFeatureParameters.DEFAULTS;
    /** The default bumper ring's centres, 157.5° down to -157.5° in 45° steps. */
    private static final double[] BEARINGS = new double[8];

    static {
        for (int k = 0; k < 8; k++) {
            BEARINGS[k] = Math.toRadians(157.5 - 45 * k);
        }
    }

    @Test
    void segmentsMapOntoTheNearestFrontDirectionRearOnesOntoTheirSide() {
        // 157.5 and 112.5 clamp to +90 (index 0); 67.5: |67.5-50| = 17.5 < 22.5 -> +50 (1); 22.5: 7.5 from +30 (2)
        int[] expected = {0, 0, 1, 2, 5, 6, 7, 7};
        for (int k = 0; k < 8; k++) {
            assertEquals(expected[k], TouchFeatureMapCodelet.directionOf(BEARINGS[k], P), "segment " + k);
        }
    }

    @Test
    void touchMapWeighsContactsByRecency() {
        Mind mind = Mind.stepped(100);
        MemoryObject bumper = mind.createMemoryObject("BUMPER");
        MemoryObject map = mind.createMemoryObject("TOUCH_FM");
        mind.insertCodelet(new TouchFeatureMapCodelet(bumper, map, BEARINGS, P), CyclePhase.PERCEPTION);
        mind.step();
        assertEquals(null, map.getI(), "no reading yet: no map");
        long n = BumperReading.NEVER;
        // at t = 1500: segment 1 touched at 1000 (age 500), 6 at 1500 (age 0), 5 at 0 (age 1500), 2 at -600 (age 2100)
        bumper.setI(new BumperReading(1500, new boolean[8], new long[] {n, 1000, -600, n, n, 0, 1500, n}));
        mind.step();
        double[] expected = new double[8];
        expected[0] = Math.exp(-0.5);
        expected[7] = 1.0;
        expected[6] = Math.exp(-1.5);
        // segment 2's contact is older than the 2000 ms window
        assertArrayEquals(expected, ((TimedMap) map.getI()).toArray(), 1e-15);
        // segments 0 and 1 both count on direction 0: the more recent wins
        bumper.setI(new BumperReading(2000, new boolean[8], new long[] {1900, 1000, n, n, n, n, n, n}));
        mind.step();
        assertEquals(Math.exp(-0.1), ((TimedMap) map.getI()).get(0), 1e-15);
        bumper.setI(BumperReading.untouched(8, 3000));
        mind.step();
        assertArrayEquals(new double[8], ((TimedMap) map.getI()).toArray(), "never touched: zeros");
    }

    @Test
    void hearingMapPutsTheLoudnessAtTheEstimatedBearing() {
        double[] out = new double[8];
        // source 1 m to the left (see TouchAndHearingTest): I_L = 1/0.64, I_R = 0.5/1.44
        double l = 1 / 0.64;
        double r = 0.5 / 1.44;
        HearingFeatureMapCodelet.compute(l, r, P, out);
        // r = (l - r)/(l + r) = 0.6364 -> 57.3°, nearest +50° (index 1); loudness min(1, 1.91/0.5) = 1
        assertEquals(0.6363636, (l - r) / (l + r), 1e-6);
        double[] expected = new double[8];
        expected[1] = 1.0;
        assertArrayEquals(expected, out, 0.0);
        // the same on the right
        HearingFeatureMapCodelet.compute(r, l, P, out);
        expected = new double[8];
        expected[6] = 1.0;
        assertArrayEquals(expected, out, 0.0);
        // equal and quiet: straight ahead, +10° and -10° tie, the lower index (3); loudness 0.2/0.5
        HearingFeatureMapCodelet.compute(0.1, 0.1, P, out);
        expected = new double[8];
        expected[3] = 0.4;
        assertArrayEquals(expected, out, 1e-15);
        // only the left ear: r = 1, +90°
        HearingFeatureMapCodelet.compute(0.05, 0, P, out);
        expected = new double[8];
        expected[0] = 0.1;
        assertArrayEquals(expected, out, 1e-15);
        HearingFeatureMapCodelet.compute(0, 0, P, out);
        assertArrayEquals(new double[8], out, 0.0, "silence: zeros");
    }
}
