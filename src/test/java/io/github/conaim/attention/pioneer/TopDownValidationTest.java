package io.github.conaim.attention.pioneer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.Winner;
import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sensory.pioneer.PioneerFeatureParameters;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The top-down map (beyond the thesis), validated in the style of §6.6 on fixed readings: with no
 * salient stimulus the winner follows the goal; with a salient stimulus bottom-up wins unless the
 * top-down weight is raised past the stimulus's margin.
 *
 * <p>Readings: sonar 1 m everywhere (saturated), laser 10 m everywhere, or with one ray of
 * direction 1's slice at 0 m. From the second cycle on the readings do not change, so F1 = 1 in
 * every direction (every sensor shares the "unchanged" sign; score count/N = 1); at the first
 * F1 = 0 (no reading at t−1). F2 = |ô − mean ô|: 0 everywhere without the stimulus; with it
 * 179/180 in direction 1 and 1/180 elsewhere. So, with a goal of 1 towards direction 5 and weight
 * w, from the second cycle C[1] = 1 + 179/180 and C[5] = 1 + 1/180 + w: the goal wins when
 * w &gt; 178/180.
 */
class TopDownValidationTest {

    private static final int N = 8;
    private static final int STIMULUS = 1;
    private static final int GOAL = 5;

    private static final class Rig {
        final Mind mind = Mind.stepped(100);
        final MemoryObject sonar = mind.createMemoryObject("SONAR", filled(N, 1.0));
        final MemoryObject laser = mind.createMemoryObject("LASER", filled(180, 10.0));
        final AttentionPathway pathway;

        Rig(TopDownParameters topDown, boolean stimulus) {
            if (stimulus) {
                double[] l = filled(180, 10.0);
                l[PioneerFeatureParameters.DEFAULTS.sliceStart(STIMULUS)] = 0.0;
                laser.setI(l);
            }
            pathway = AttentionPathway.install(mind, sonar, laser, AttentionParameters.DEFAULTS.withTopDown(topDown));
        }

        List<Integer> run(int cycles) {
            List<Integer> focus = new ArrayList<>();
            for (int i = 0; i < cycles; i++) {
                mind.step();
                focus.add(pathway.winner());
            }
            return focus;
        }
    }

    private static double[] filled(int n, double v) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }

    private static List<Integer> repeat(int value, int times) {
        List<Integer> l = new ArrayList<>();
        for (int i = 0; i < times; i++) {
            l.add(value);
        }
        return l;
    }

    @Test
    void withoutSalienceTheThesisPathwayFallsOnTheTiesLowestIndexWhateverTheGoal() {
        Rig thesis = new Rig(TopDownParameters.OFF, false);
        // cycle 1: C = 0, no winner; then C = F1 = 1 everywhere: a tie, broken at index 0
        List<Integer> expected = new ArrayList<>(List.of(-1));
        expected.addAll(repeat(0, 9));
        assertEquals(expected, thesis.run(10));
        assertNull(thesis.pathway.getGoalMemory());
    }

    @Test
    void withoutSalienceTheWinnerFollowsTheGoal() {
        Rig r = new Rig(TopDownParameters.on(0.5), false);
        r.pathway.setGoal(TopDownFeatureMapCodelet.towards(GOAL, N));
        assertEquals(repeat(GOAL, 5), r.run(5)); // t = 0 … 400
        r.pathway.setGoal(TopDownFeatureMapCodelet.towards(2, N));
        assertEquals(repeat(2, 5), r.run(5)); // t = 500 … 900
        // bottom-up alone would have chosen no winner (t = 0) or index 0: the goal caused both
        assertEquals(List.of(new Winner(GOAL, 0, Winner.Origin.ENDOGENOUS), new Winner(2, 500, Winner.Origin.ENDOGENOUS)),
                r.pathway.winners());
        assertEquals(0.5, r.pathway.getWeightsMemory().getI() instanceof double[] w ? w[2] : Double.NaN);
    }

    @Test
    void aGoalOfMostFreeSpaceIsWrittenEveryCycleFromTheSonar() {
        Rig r = new Rig(TopDownParameters.towardsFreeSpace(0.5), false);
        double[] sonar = filled(N, 0.5);
        sonar[6] = 0.9; // the most free space
        r.sonar.setI(sonar);
        assertEquals(repeat(6, 3), r.run(3));
        sonar = filled(N, 0.5);
        sonar[3] = 0.8;
        r.sonar.setI(sonar);
        assertEquals(repeat(3, 3), r.run(3));
        assertEquals(List.of(new Winner(6, 0, Winner.Origin.ENDOGENOUS), new Winner(3, 300, Winner.Origin.ENDOGENOUS)),
                r.pathway.winners());
        assertEquals(TopDownFeatureMapCodelet.towards(3, N)[3], r.pathway.topDown().get(3));
    }

    @Test
    void withASalientStimulusBottomUpWinsUnlessTheTopDownWeightIsRaised() {
        double margin = 178.0 / 180.0;
        for (double w : new double[] {0.5, 0.98, 1.0, 2.0}) {
            Rig r = new Rig(TopDownParameters.on(w), true);
            r.pathway.setGoal(TopDownFeatureMapCodelet.towards(GOAL, N));
            int expected = w > margin ? GOAL : STIMULUS;
            assertEquals(repeat(expected, 5), r.run(5), "top-down weight " + w);
            Winner first = r.pathway.winners().get(0);
            assertEquals(w > margin ? Winner.Origin.ENDOGENOUS : Winner.Origin.EXOGENOUS, first.origin(), "weight " + w);
        }
    }

    @Test
    void aTopDownCodeletMayRaiseTheWeightWhileTheMindRuns() {
        Rig r = new Rig(TopDownParameters.on(0.5), true);
        r.pathway.setGoal(TopDownFeatureMapCodelet.towards(GOAL, N));
        assertEquals(repeat(STIMULUS, 3), r.run(3));
        r.pathway.getWeightsMemory().setI(new double[] {1, 1, 2}); // F1, F2, then T
        assertEquals(repeat(GOAL, 3), r.run(3));
        List<Winner> w = r.pathway.winners();
        assertEquals(List.of(new Winner(STIMULUS, 0, Winner.Origin.EXOGENOUS), new Winner(GOAL, 300, Winner.Origin.ENDOGENOUS)),
                w);
    }

    @Test
    void aGoalOfTheWrongLengthIsRejectedNamingTheMemoryAndTheSize() {
        Rig r = new Rig(TopDownParameters.on(1), false);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> r.pathway.setGoal(new double[3]));
        assertTrue(e.getMessage().contains("goal memory 'TOP_DOWN_GOAL' needs 8 weights, got 3"), e.getMessage());
        r.pathway.getGoalMemory().setI(new double[5]); // written behind the pathway's back
        CodeletFailedException f = assertThrows(CodeletFailedException.class, r.mind::step);
        String m = assertInstanceOf(IllegalStateException.class, f.getCause()).getMessage();
        assertTrue(m.contains("goal memory 'TOP_DOWN_GOAL' holds 5 weights, the top-down map has 8 directions"), m);
    }

    @Test
    void withoutATopDownMapThereIsNoGoalToSet() {
        Rig r = new Rig(TopDownParameters.OFF, false);
        assertThrows(IllegalStateException.class, () -> r.pathway.setGoal(new double[N]));
        assertEquals(2, ((double[]) r.pathway.getWeightsMemory().getI()).length);
    }
}
