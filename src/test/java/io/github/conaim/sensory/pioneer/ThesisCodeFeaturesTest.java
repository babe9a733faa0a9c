package io.github.conaim.sensory.pioneer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * The group's code's conventions of F1 and F2, against values worked by hand: the rarity
 * N/count in integer division, a sonar with nothing in range, the laser rounded to 0.01 m and
 * reversed. Slices are SPEC §4's (0-based rays 0–21, 22–43, ..., 154–179).
 */
class ThesisCodeFeaturesTest {

    private static double[] filled(int n, double v) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }

    private static PioneerFeatures features(DirectionScore s, ReadingConvention r) {
        return new PioneerFeatures(PioneerFeatureParameters.DEFAULTS.withDirectionScore(s).withReadings(r));
    }

    @Test
    void codeRarityIsIntegerDivisionOfNByTheCount() {
        assertEquals(1.0, DirectionScore.CODE_RARITY.score(180, 180));
        assertEquals(1.0, DirectionScore.CODE_RARITY.score(91, 180)); // 180 / 91 = 1 in integer division
        assertEquals(2.0, DirectionScore.CODE_RARITY.score(90, 180));
        assertEquals(60.0, DirectionScore.CODE_RARITY.score(3, 180));
        assertEquals(182.0, DirectionScore.CODE_RARITY.score(1, 182));
        assertEquals(2.0, DirectionScore.CODE_RARITY.score(3, 8)); // 8 / 3 = 2
        assertFalse(DirectionScore.CODE_RARITY.unitInterval());
        assertTrue(DirectionScore.RARITY.unitInterval());
        assertEquals(1.0 - 3.0 / 8, DirectionScore.RARITY.score(3, 8), 1e-15);
    }

    @Test
    void codeRarityOnAKnownBuffer() {
        // sonar: prev all 0.5 m; now signs [-1, +1, 0, -1, +1, 0, -1, 0]: counts 3, 2, 3
        double[] sonarPrev = filled(8, 0.5);
        double[] sonarNow = {0.4, 0.6, 0.5, 0.4, 0.6, 0.5, 0.4, 0.5};
        // laser: 3 rays approach (rays 30, 31, 32, slice 1), the other 177 unchanged
        double[] laserPrev = filled(180, 5.0);
        double[] laserNow = laserPrev.clone();
        laserNow[30] = 4.0;
        laserNow[31] = 4.0;
        laserNow[32] = 4.0;
        double[] out = new double[8];
        features(DirectionScore.CODE_RARITY, ReadingConvention.SPEC).direction(sonarPrev, sonarNow, laserPrev,
                laserNow, out);
        // sonar z: sign -1 -> 8/3 = 2, +1 -> 8/2 = 4, 0 -> 8/3 = 2; laser: approach 180/3 = 60, unchanged 180/177 = 1
        assertArrayEquals(new double[] {2, 60, 2, 2, 4, 2, 2, 2}, out);
        // the agreement score of the same buffer stays in [0, 1]
        features(DirectionScore.AGREEMENT, ReadingConvention.SPEC).direction(sonarPrev, sonarNow, laserPrev, laserNow,
                out);
        assertEquals(177.0 / 180, out[0], 1e-15);
    }

    @Test
    void sonarWithNothingInRangeCountsOnlyBetweenTwoDetections() {
        // sonar 0 goes from 0.5 m to nothing (reads the 1 m range), sonar 1 from nothing to 0.5 m,
        // sonar 2 approaches 0.6 -> 0.4, the others read nothing both times
        double[] prev = {0.5, 1.0, 0.6, 1.0, 1.0, 1.0, 1.0, 1.0};
        double[] now = {1.0, 0.5, 0.4, 1.0, 1.0, 1.0, 1.0, 1.0};
        double[] laser = filled(180, 5.0);
        double[] range = new double[8];
        double[] zero = new double[8];
        features(DirectionScore.AGREEMENT, ReadingConvention.SPEC).direction(prev, now, laser, laser, range);
        features(DirectionScore.AGREEMENT, ReadingConvention.SPEC.withSonar(ReadingConvention.SonarNoDetection.ZERO))
                .direction(prev, now, laser, laser, zero);
        // SPEC: signs [+1, -1, -1, 0 x5]: z = [1/8, 2/8, 2/8, 5/8...]; the laser (all unchanged) gives 1 everywhere
        // so compare the sonar's part through a laser that changes in every ray by the same sign
        double[] laserNow = filled(180, 4.0);
        features(DirectionScore.AGREEMENT, ReadingConvention.SPEC).direction(prev, now, laser, laserNow, range);
        assertArrayEquals(new double[] {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, range); // laser agreement 180/180
        // with a rarity score the laser's all-agreeing change scores 0, leaving the sonar's own
        features(DirectionScore.RARITY, ReadingConvention.SPEC).direction(prev, now, laser, laserNow, range);
        assertArrayEquals(new double[] {1 - 1.0 / 8, 1 - 2.0 / 8, 1 - 2.0 / 8, 1 - 5.0 / 8, 1 - 5.0 / 8, 1 - 5.0 / 8,
            1 - 5.0 / 8, 1 - 5.0 / 8}, range, 1e-15);
        features(DirectionScore.RARITY, ReadingConvention.SPEC.withSonar(ReadingConvention.SonarNoDetection.ZERO))
                .direction(prev, now, laser, laserNow, zero);
        // ZERO: only sonar 2 detects both times: signs [0, 0, -1, 0 x5]: z = [1 - 7/8, ..., 1 - 1/8 at 2]
        assertArrayEquals(new double[] {1 - 7.0 / 8, 1 - 7.0 / 8, 1 - 1.0 / 8, 1 - 7.0 / 8, 1 - 7.0 / 8, 1 - 7.0 / 8,
            1 - 7.0 / 8, 1 - 7.0 / 8}, zero, 1e-15);
    }

    @Test
    void laserRoundingToACentimetreHidesChangesUnderHalfACentimetre() {
        assertEquals(1.23, ReadingConvention.LaserRounding.CENTIMETRE.apply(1.2349), 0.0);
        assertEquals(1.24, ReadingConvention.LaserRounding.CENTIMETRE.apply(1.2351), 0.0);
        assertEquals(1.2349, ReadingConvention.LaserRounding.NONE.apply(1.2349), 0.0);
        double[] sonar = filled(8, 0.5);
        double[] prev = filled(180, 5.0);
        double[] now = prev.clone();
        now[0] = 4.997; // a 3 mm approach: a change as measured, none to the centimetre
        double[] measured = new double[8];
        double[] rounded = new double[8];
        features(DirectionScore.CODE_RARITY, ReadingConvention.SPEC).direction(sonar, sonar, prev, now, measured);
        features(DirectionScore.CODE_RARITY, ReadingConvention.SPEC.withLaserRounding(
                ReadingConvention.LaserRounding.CENTIMETRE)).direction(sonar, sonar, prev, now, rounded);
        assertEquals(180.0, measured[0]); // the one approaching ray: 180 / 1
        assertEquals(1.0, measured[1]); // sonar 8/8 = 1, laser 180/179 = 1
        assertArrayEquals(filled(8, 1.0), rounded); // every ray unchanged: 180/180
    }

    @Test
    void reversedLaserMovesAChangeToTheMirrorSlice() {
        double[] sonar = filled(8, 0.5);
        double[] prev = filled(180, 5.0);
        double[] now = prev.clone();
        now[5] = 4.0; // slice 0 as scanned; reversed it is ray 174, slice 7
        double[] asScanned = new double[8];
        double[] reversed = new double[8];
        features(DirectionScore.CODE_RARITY, ReadingConvention.SPEC).direction(sonar, sonar, prev, now, asScanned);
        features(DirectionScore.CODE_RARITY, ReadingConvention.SPEC.withLaserOrder(
                ReadingConvention.LaserOrder.REVERSED)).direction(sonar, sonar, prev, now, reversed);
        assertEquals(180.0, asScanned[0]);
        assertEquals(1.0, asScanned[7]);
        assertEquals(1.0, reversed[0]);
        assertEquals(180.0, reversed[7]);
        // F2 too: one near ray, far from the mean, in slice 0 or in slice 7
        double[] f2 = new double[8];
        double[] f2r = new double[8];
        features(DirectionScore.AGREEMENT, ReadingConvention.SPEC).distance(now, f2);
        features(DirectionScore.AGREEMENT, ReadingConvention.SPEC.withLaserOrder(ReadingConvention.LaserOrder.REVERSED))
                .distance(now, f2r);
        assertEquals(f2[0], f2r[7], 0.0);
        assertEquals(f2[7], f2r[0], 0.0);
        assertNotEquals(f2[0], f2[7]);
    }

    @Test
    void theSpecConventionLeavesTheMapsAsTheyWere() {
        double[] sonarPrev = {0.5, 1.0, 0.6, 1.0, 0.3, 1.0, 0.2, 1.0};
        double[] sonarNow = {1.0, 0.5, 0.4, 1.0, 0.35, 1.0, 0.2, 0.9};
        double[] laserPrev = new double[180];
        double[] laserNow = new double[180];
        for (int i = 0; i < 180; i++) {
            laserPrev[i] = 2 + Math.sin(i * 0.1);
            laserNow[i] = 2 + Math.sin(i * 0.1 + 0.003);
        }
        for (DirectionScore s : DirectionScore.values()) {
            double[] a = new double[8];
            double[] b = new double[8];
            new PioneerFeatures(PioneerFeatureParameters.DEFAULTS.withDirectionScore(s)).direction(sonarPrev, sonarNow,
                    laserPrev, laserNow, a);
            features(s, ReadingConvention.SPEC).direction(sonarPrev, sonarNow, laserPrev, laserNow, b);
            assertArrayEquals(a, b, 0.0);
        }
        assertEquals(PioneerFeatureParameters.DEFAULTS, PioneerFeatureParameters.DEFAULTS.withReadings(
                ReadingConvention.SPEC));
        assertEquals(PioneerFeatureParameters.DEFAULTS.toString(), new PioneerFeatureParameters(1.0, 10.0, 8, 180,
                new int[] {0, 22, 44, 66, 88, 110, 132, 154}, DirectionScore.AGREEMENT).toString());
    }
}
