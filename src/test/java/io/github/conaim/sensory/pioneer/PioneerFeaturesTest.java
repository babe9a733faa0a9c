package io.github.conaim.sensory.pioneer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * Eqs. 6.1–6.5 against values worked by hand. Counts are written as fractions of 8 (sonars) and
 * 180 (laser rays); slices are SPEC §4's 1-based [1,22], [23,44], ..., [133,154], [155,180],
 * i.e. 0-based rays 0–21, 22–43, 44–65, 66–87, 88–109, 110–131, 132–153, 154–179.
 */
class PioneerFeaturesTest {

    private static final double EPS = 1e-12;

    private static PioneerFeatures features(DirectionScore s) {
        return new PioneerFeatures(PioneerFeatureParameters.DEFAULTS.withDirectionScore(s));
    }

    private static double[] filled(int n, double v) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }

    private static void fill(double[] a, int fromInclusive, int toInclusive, double v) {
        Arrays.fill(a, fromInclusive, toInclusive + 1, v);
    }

    @Test
    void defaultSlicesAreSevenOf22AndALastOf26() {
        PioneerFeatureParameters p = PioneerFeatureParameters.DEFAULTS;
        for (int k = 0; k < 7; k++) {
            assertEquals(22 * k, p.sliceStart(k));
            assertEquals(22, p.sliceEnd(k) - p.sliceStart(k));
        }
        assertEquals(154, p.sliceStart(7));
        assertEquals(180, p.sliceEnd(7));
        assertEquals(1.0, p.sonarRangeM());
        assertEquals(10.0, p.laserRangeM());
        assertEquals(DirectionScore.AGREEMENT, p.directionScore());
    }

    @Test
    void signAndNormalisation() {
        assertEquals(1, PioneerFeatures.sign(0.1));
        assertEquals(-1, PioneerFeatures.sign(-1e-9));
        assertEquals(0, PioneerFeatures.sign(0.0));
        assertEquals(0.5, PioneerFeatures.normalise(0.5, 1.0));
        assertEquals(0.25, PioneerFeatures.normalise(2.5, 10.0));
        assertEquals(1.0, PioneerFeatures.normalise(12.0, 10.0)); // beyond range: saturates
        assertEquals(0.0, PioneerFeatures.normalise(-1.0, 10.0));
    }

    // sonar: prev all 0.5 m; now signs [-1, +1, 0, -1, +1, 0, -1, 0] -> count(-1) = 3, count(+1) = 2, count(0) = 3
    private static final double[] SONAR_PREV = filled(8, 0.5);
    private static final double[] SONAR_NOW = {0.4, 0.6, 0.5, 0.4, 0.6, 0.5, 0.4, 0.5};

    // laser: prev all 5 m; now rays 22..31 (10 rays of slice 1) closer, all of slice 2 (44..65) farther,
    // ray 153 (the last of slice 6) farther and all of slice 7 (154..179, 26 rays) closer:
    // count(-1) = 10 + 26 = 36, count(+1) = 22 + 1 = 23, count(0) = 180 - 59 = 121
    private static double[] laserNow() {
        double[] l = filled(180, 5.0);
        fill(l, 22, 31, 4.0);
        fill(l, 44, 65, 6.0);
        l[153] = 7.0;
        fill(l, 154, 179, 3.0);
        return l;
    }

    @Test
    void directionScoresAgreementCountOverN() {
        double[] f1 = new double[8];
        features(DirectionScore.AGREEMENT).direction(SONAR_PREV, SONAR_NOW, filled(180, 5.0), laserNow(), f1);
        // z1 = [3, 2, 3, 3, 2, 3, 3, 3] / 8 (ties: -1 and 0 both occur 3 times)
        // slice maxima of z2: s0 121 (all 0), s1 121 (0 and -1), s2 23 (all +1), s3-s5 121, s6 121 (0 and one +1),
        // s7 36 (all -1), over 180
        double[] expected = {
            Math.max(3 / 8.0, 121 / 180.0), Math.max(2 / 8.0, 121 / 180.0), Math.max(3 / 8.0, 23 / 180.0),
            Math.max(3 / 8.0, 121 / 180.0), Math.max(2 / 8.0, 121 / 180.0), Math.max(3 / 8.0, 121 / 180.0),
            Math.max(3 / 8.0, 121 / 180.0), Math.max(3 / 8.0, 36 / 180.0)};
        assertArrayEquals(expected, f1, EPS);
        assertEquals(0.375, f1[2], EPS); // the sonar wins where its slice agrees little
        assertEquals(121 / 180.0, f1[0], EPS);
    }

    @Test
    void directionScoresRarityOneMinusCountOverN() {
        double[] f1 = new double[8];
        features(DirectionScore.RARITY).direction(SONAR_PREV, SONAR_NOW, filled(180, 5.0), laserNow(), f1);
        // z1 = 1 - [3, 2, 3, 3, 2, 3, 3, 3]/8 = [5, 6, 5, 5, 6, 5, 5, 5]/8
        // z2: 0 -> 59/180, -1 -> 144/180, +1 -> 157/180
        // slices: s0 59, s1 max(59,144)=144, s2 157, s3-s5 59, s6 max(59,157)=157 (ray 153), s7 144 (26 rays, all -1)
        double[] expected = {
            Math.max(5 / 8.0, 59 / 180.0), Math.max(6 / 8.0, 144 / 180.0), Math.max(5 / 8.0, 157 / 180.0),
            Math.max(5 / 8.0, 59 / 180.0), Math.max(6 / 8.0, 59 / 180.0), Math.max(5 / 8.0, 59 / 180.0),
            Math.max(5 / 8.0, 157 / 180.0), Math.max(5 / 8.0, 144 / 180.0)};
        assertArrayEquals(expected, f1, EPS);
        // boundaries: ray 22 is in slice 1, not 0; ray 153 in slice 6, not 7
        assertEquals(0.625, f1[0], EPS);
        assertEquals(157 / 180.0, f1[6], EPS);
        assertEquals(0.8, f1[7], EPS);
    }

    @Test
    void firstCycleWithoutPreviousReadingIsAllZeros() {
        for (DirectionScore s : DirectionScore.values()) {
            double[] f1 = filled(8, 7.0);
            features(s).direction(null, SONAR_NOW, null, laserNow(), f1);
            assertArrayEquals(new double[8], f1, 0.0, s.name());
        }
    }

    @Test
    void allEqualInputsAgreeFullyAndAreNeverRare() {
        double[] f1 = new double[8];
        double[] sonar = filled(8, 0.7);
        double[] laser = filled(180, 3.0);
        features(DirectionScore.AGREEMENT).direction(sonar, sonar, laser, laser, f1);
        assertArrayEquals(filled(8, 1.0), f1, EPS); // every sign is 0: count = N
        features(DirectionScore.RARITY).direction(sonar, sonar, laser, laser, f1);
        assertArrayEquals(filled(8, 0.0), f1, EPS);
        // everything approaching together is also full agreement
        features(DirectionScore.AGREEMENT).direction(sonar, filled(8, 0.6), laser, filled(180, 2.0), f1);
        assertArrayEquals(filled(8, 1.0), f1, EPS);
    }

    @Test
    void directionSeesNormalisedReadingsSoSaturatedChangesAreNoChange() {
        double[] f1 = new double[8];
        double[] sonarPrev = filled(8, 0.5);
        sonarPrev[0] = 1.5; // beyond the 1 m range: 1.0 normalised
        double[] sonarNow = filled(8, 0.5);
        sonarNow[0] = 0.9;  // 0.9 normalised: approaching
        double[] laserPrev = filled(180, 12.0);
        double[] laserNow = filled(180, 11.0); // both saturate at 10 m: no change
        features(DirectionScore.AGREEMENT).direction(sonarPrev, sonarNow, laserPrev, laserNow, f1);
        // sonar signs [-1, 0 x7]: z1 = [1/8, 7/8 x7]; laser all 0: every slice 180/180
        assertArrayEquals(filled(8, 1.0), f1, EPS);
        features(DirectionScore.RARITY).direction(sonarPrev, sonarNow, laserPrev, laserNow, f1);
        double[] expected = filled(8, 1 / 8.0);
        expected[0] = 7 / 8.0;
        assertArrayEquals(expected, f1, EPS);
    }

    @Test
    void distanceIsTheDeviationFromTheMeanNormalisedOnce() {
        // all 10 m except slice 3 (rays 66..87) at 5 m: normalised 1 and 0.5, mean = (158 + 11) / 180 = 169/180
        double[] laser = filled(180, 10.0);
        fill(laser, 66, 87, 5.0);
        double[] f2 = new double[8];
        features(DirectionScore.AGREEMENT).distance(laser, f2);
        double far = 11 / 180.0;  // |1 - 169/180|
        double near = 79 / 180.0; // |0.5 - 169/180|
        assertArrayEquals(new double[] {far, far, far, near, far, far, far, far}, f2, EPS);
    }

    @Test
    void distanceTakesTheMaxOverEachSliceOf22And26() {
        // 10 m everywhere except: ray 21 = 6 m (last of slice 0), ray 22 = 7 m (first of slice 1), ray 153 = 0 m
        // (last of slice 6), ray 154 = 4 m and ray 179 = 3 m (first and last of slice 7).
        // Normalised: 0.6, 0.7, 0, 0.4, 0.3 and 175 ones; sum = 177, mean = 177/180.
        double[] laser = filled(180, 10.0);
        laser[21] = 6.0;
        laser[22] = 7.0;
        laser[153] = 0.0;
        laser[154] = 4.0;
        laser[179] = 3.0;
        double[] f2 = new double[8];
        features(DirectionScore.AGREEMENT).distance(laser, f2);
        double[] expected = {
            69 / 180.0,  // |108 - 177| / 180, ray 21
            51 / 180.0,  // |126 - 177| / 180, ray 22
            3 / 180.0, 3 / 180.0, 3 / 180.0, 3 / 180.0, // |180 - 177| / 180
            177 / 180.0, // ray 153 at 0 m
            123 / 180.0}; // max(|72 - 177|, |54 - 177|) / 180: ray 179 beats ray 154
        assertArrayEquals(expected, f2, EPS);
    }

    @Test
    void distanceOfAllEqualReadingsIsZeroAndSaturatesBeyondRange() {
        double[] f2 = new double[8];
        features(DirectionScore.AGREEMENT).distance(filled(180, 4.2), f2);
        assertArrayEquals(new double[8], f2, EPS);
        // a reading of 15 m counts as 10 m: same map as with 10 m
        double[] a = filled(180, 15.0);
        a[100] = 0.0;
        double[] b = filled(180, 10.0);
        b[100] = 0.0;
        double[] fa = new double[8];
        double[] fb = new double[8];
        features(DirectionScore.AGREEMENT).distance(a, fa);
        features(DirectionScore.AGREEMENT).distance(b, fb);
        assertArrayEquals(fb, fa, 0.0);
        assertEquals(179 / 180.0, fb[4], EPS); // ray 100 is in slice 4 (88..109); divided by 10 m once, not twice
    }

    @Test
    void wrongLengthsAreRejected() {
        PioneerFeatures f = features(DirectionScore.AGREEMENT);
        assertThrows(IllegalArgumentException.class, () -> f.distance(new double[179], new double[8]));
        assertThrows(IllegalArgumentException.class,
                () -> f.direction(new double[7], new double[8], null, new double[180], new double[8]));
        assertThrows(IllegalArgumentException.class, () -> new PioneerFeatureParameters(1, 10, 8, 180,
                new int[] {0, 22, 44, 66, 88, 110, 132}, DirectionScore.AGREEMENT));
        assertThrows(IllegalArgumentException.class, () -> new PioneerFeatureParameters(1, 10, 8, 180,
                new int[] {0, 22, 44, 66, 66, 110, 132, 154}, DirectionScore.AGREEMENT));
    }
}
