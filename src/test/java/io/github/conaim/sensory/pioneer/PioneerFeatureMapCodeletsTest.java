package io.github.conaim.sensory.pioneer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sensory.SensorBufferCodelet;
import io.github.conaim.sensory.TimedMap;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** The direction and distance codelets read the newest two buffered snapshots. */
class PioneerFeatureMapCodeletsTest {

    private final Mind mind = Mind.stepped(100);
    private final MemoryObject sonar = mind.createMemoryObject("SONAR");
    private final MemoryObject laser = mind.createMemoryObject("LASER");
    private final MemoryObject direction = mind.createMemoryObject("F1");
    private final MemoryObject distance = mind.createMemoryObject("F2");

    PioneerFeatureMapCodeletsTest() {
        MemoryObject sb = mind.createMemoryObject("SONAR_BUFFER");
        MemoryObject lb = mind.createMemoryObject("LASER_BUFFER");
        mind.insertCodelet(SensorBufferCodelet.ofRanges(sonar, sb, 50), CyclePhase.PERCEPTION);
        mind.insertCodelet(SensorBufferCodelet.ofRanges(laser, lb, 50), CyclePhase.PERCEPTION);
        mind.insertCodelet(new DirectionFeatureMapCodelet(sb, lb, direction, PioneerFeatureParameters.DEFAULTS),
                CyclePhase.PERCEPTION);
        mind.insertCodelet(new DistanceFeatureMapCodelet(lb, distance, PioneerFeatureParameters.DEFAULTS),
                CyclePhase.PERCEPTION);
    }

    private static double[] filled(int n, double v) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }

    @Test
    void nothingBeforeTheFirstReadingThenZerosThenTheTemporalDifference() {
        mind.step();
        assertNull(direction.getI());
        assertNull(distance.getI());

        double[] l0 = filled(180, 10.0);
        Arrays.fill(l0, 66, 88, 5.0); // slice 3 at 5 m
        sonar.setI(filled(8, 1.0));
        laser.setI(l0);
        mind.step(); // t = 100: first reading
        TimedMap f1 = (TimedMap) direction.getI();
        assertArrayEquals(new double[8], f1.toArray(), 0.0);
        assertEquals(100L, f1.getTimestamp());
        double far = 11 / 180.0;
        double near = 79 / 180.0;
        assertArrayEquals(new double[] {far, far, far, near, far, far, far, far},
                ((TimedMap) distance.getI()).toArray(), 1e-12);

        // sonar 2 approaches; slice 2 (rays 44..65) approaches
        double[] s1 = filled(8, 1.0);
        s1[2] = 0.8;
        double[] l1 = l0.clone();
        Arrays.fill(l1, 44, 66, 8.0);
        sonar.setI(s1);
        laser.setI(l1);
        mind.step(); // t = 200
        // z1: 7/8 unchanged, 1/8 for sonar 2; z2: 158/180 unchanged, 22/180 for slice 2
        double[] expected = filled(8, Math.max(7 / 8.0, 158 / 180.0));
        expected[2] = Math.max(1 / 8.0, 22 / 180.0);
        assertArrayEquals(expected, ((TimedMap) direction.getI()).toArray(), 1e-12);
        // mean = (136 + 22 * 0.5 + 22 * 0.8) / 180
        double mean = (136 + 11 + 17.6) / 180;
        double[] f2 = filled(8, 1 - mean);
        f2[2] = mean - 0.8;
        f2[3] = mean - 0.5;
        assertArrayEquals(f2, ((TimedMap) distance.getI()).toArray(), 1e-12);

        mind.step(); // t = 300: same readings again, every sign 0
        assertArrayEquals(filled(8, 1.0), ((TimedMap) direction.getI()).toArray(), 1e-12);
    }
}
