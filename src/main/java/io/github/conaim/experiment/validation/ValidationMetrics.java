package io.github.conaim.experiment.validation;

import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.Winner;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * What the attentional modules validation (thesis §6.6) measures over one run, computed from its
 * trace alone (a pure function of the samples, so it can be checked by hand).
 *
 * <p><b>Winners.</b> A <em>switch</em> is a cycle whose winner differs from the last cycle that had
 * one; a <em>recorded</em> winner is one appended to the active list (SPEC §5). The distribution
 * counts cycles per winning index.
 *
 * <p><b>The Braitenberg robot.</b> A cycle's winner <em>points at the robot</em> when it is the
 * index nearest the robot's ground-truth bearing and the robot is in the front half-plane
 * ({@link ValidationSample#robotIndex}); every other winner points at static scenery (walls and
 * objects: nothing else moves). The chance level is what a winner drawn from the run's own
 * distribution, independently of the robot, would score: Σ_i P(winner = i)·P(robot at i) over the
 * cycles that have a winner and the robot in view.
 *
 * <p><b>Attentional course.</b> For every recorded winner (ξ, t_f) whose course ends within the
 * run, M(t_f + Δ)[ξ] for Δ = 0, period, …, pre + exc + inh; {@link #courseMean} is their mean,
 * which overlapping winners blur but should still show excitation (&gt; 1 in [pre, pre + exc]) and
 * then inhibition (&lt; 1 in (pre + exc, pre + exc + inh]).
 *
 * @param cycles                    cycles in the run
 * @param periodMs                  ms per cycle
 * @param cyclesWithWinner          cycles whose max L was positive
 * @param recordedWinners           winners appended to the active list
 * @param switches                  winner changes between cycles that have one
 * @param winnerCycles              cycles won by each index, 8 values
 * @param recordedPerIndex          recorded winners at each index, 8 values
 * @param robotInViewCycles         cycles with the Braitenberg robot in the front half-plane
 * @param winnerAndRobotCycles      cycles with a winner and the robot in view
 * @param winnerAtRobotCycles       cycles whose winner points at the robot
 * @param recordedAtRobot           recorded winners pointing at the robot when they fired
 * @param chanceAtRobot             the chance level of {@code winnerAtRobotCycles / winnerAndRobotCycles}
 * @param courseMean                mean M[ξ] at Δ = k·period after a recorded winner, k = 0..course/period
 * @param courseWinners             recorded winners averaged into {@code courseMean}
 * @param iorWindows                {pre, pre + exc, pre + exc + inh}, ms
 * @param cyclesWithAllMapsFraction cycles after the first with all five maps of 8 values, as a fraction
 * @param salienceProductErrorMax   max |L(t) − C(t)·M(t−1)| over the run
 * @param initialDeviationMax       max |M − 1| of the attentional map before the first cycle
 * @param inhibitedCycles           cycles where M &lt; 1 at the index of a winner in its inhibition period
 */
public record ValidationMetrics(int cycles, long periodMs, int cyclesWithWinner, int recordedWinners, int switches,
        int[] winnerCycles, int[] recordedPerIndex, int robotInViewCycles, int winnerAndRobotCycles,
        int winnerAtRobotCycles, int recordedAtRobot, double chanceAtRobot, double[] courseMean, int courseWinners,
        long[] iorWindows, double cyclesWithAllMapsFraction, double salienceProductErrorMax,
        double initialDeviationMax, int inhibitedCycles) {

    /** Design metric (ThesisDesigns.validation): fraction of cycles after the first with all maps. */
    public static final String METRIC_ALL_MAPS = "validation.cyclesWithAllMaps.fraction";
    /** Design metric: max |L − C ⊙ M(t−1)|. */
    public static final String METRIC_PRODUCT_ERROR = "validation.salienceProductError.max";
    /** Design metric: max |M − 1| before the first cycle. */
    public static final String METRIC_INITIAL_M = "validation.initialAttentionalMap.deviationFromOne.max";
    /** Design metric: distinct winning indices. */
    public static final String METRIC_DISTINCT = "validation.winners.distinctIndices";
    /** Design metric: cycles with inhibition visible at a winner's index. */
    public static final String METRIC_INHIBITED = "validation.ior.inhibitedCycles";

    /** Copies the arrays. */
    public ValidationMetrics {
        winnerCycles = winnerCycles.clone();
        recordedPerIndex = recordedPerIndex.clone();
        courseMean = courseMean.clone();
        iorWindows = iorWindows.clone();
    }

    /**
     * @param trace       the run's samples, one per cycle, in time order, every {@code periodMs}
     * @param recorded    the winners recorded during the run, in firing order
     * @param initialM    the attentional map before the first cycle
     * @param ior         the course's windows (pre, excitation, inhibition)
     * @param periodMs    ms per cycle
     * @return the metrics
     */
    public static ValidationMetrics of(List<ValidationSample> trace, List<Winner> recorded, double[] initialM,
            IorParameters ior, long periodMs) {
        int n = trace.size();
        int size = initialM.length;
        int withWinner = 0;
        int switches = 0;
        int last = -1;
        int[] perIndex = new int[size];
        int inView = 0;
        int winnerAndRobot = 0;
        int atRobot = 0;
        int[] robotPerIndex = new int[size];
        int[] winnerWithRobot = new int[size];
        int allMaps = 0;
        double productError = 0;
        double[] previousM = initialM.clone();
        for (int k = 0; k < n; k++) {
            ValidationSample s = trace.get(k);
            if (s.hasWinner()) {
                withWinner++;
                perIndex[s.winner()]++;
                if (last >= 0 && s.winner() != last) {
                    switches++;
                }
                last = s.winner();
            }
            if (s.robotInView()) {
                inView++;
                if (s.hasWinner()) {
                    winnerAndRobot++;
                    robotPerIndex[s.robotIndex()]++;
                    winnerWithRobot[s.winner()]++;
                    if (s.winnerAtRobot()) {
                        atRobot++;
                    }
                }
            }
            boolean complete = true;
            for (MapKind m : MapKind.values()) {
                complete &= s.mapSize(m) == size;
            }
            if (k > 0 && complete) {
                allMaps++;
            }
            double[] c = s.map(MapKind.COMBINED);
            double[] l = s.map(MapKind.SALIENCE);
            if (c != null && l != null) {
                for (int i = 0; i < size; i++) {
                    productError = Math.max(productError, Math.abs(l[i] - c[i] * previousM[i]));
                }
            }
            double[] m = s.map(MapKind.ATTENTIONAL);
            if (m != null) {
                previousM = m;
            }
        }
        double chance = chance(winnerWithRobot, robotPerIndex, winnerAndRobot);
        int[] recordedPer = new int[size];
        int recordedAt = 0;
        long t0 = n == 0 ? 0 : trace.get(0).tMs();
        for (Winner w : recorded) {
            recordedPer[w.index()]++;
            int k = index(w.firingTime(), t0, periodMs, n);
            if (k >= 0 && trace.get(k).robotIndex() == w.index()) {
                recordedAt++;
            }
        }
        long pre = ior.preMs();
        long excEnd = pre + ior.excitationMs();
        long end = ior.courseMs();
        int steps = (int) (end / periodMs);
        Course course = course(trace, recorded, t0, periodMs, steps);
        int inhibited = inhibitedCycles(trace, recorded, excEnd, end);
        double initialDeviation = 0;
        for (double v : initialM) {
            initialDeviation = Math.max(initialDeviation, Math.abs(v - 1.0));
        }
        return new ValidationMetrics(n, periodMs, withWinner, recorded.size(), switches, perIndex, recordedPer, inView,
                winnerAndRobot, atRobot, recordedAt, chance, course.mean(), course.averaged(), new long[] {pre, excEnd, end},
                n <= 1 ? 1.0 : (double) allMaps / (n - 1), productError, initialDeviation, inhibited);
    }

    /** @return the chance that the winner points at the robot, from the two indices' frequencies */
    private static double chance(int[] winnerWithRobot, int[] robotPerIndex, int winnerAndRobot) {
        int size = winnerWithRobot.length;
        double chance = 0;
        if (winnerAndRobot > 0) {
            for (int i = 0; i < size; i++) {
                chance += (double) winnerWithRobot[i] / winnerAndRobot * robotPerIndex[i] / winnerAndRobot;
            }
        }
        return chance;
    }

    /** The attentional course around recorded winners: its mean per cycle, over how many winners. */
    private record Course(double[] mean, int averaged) {
    }

    private static Course course(List<ValidationSample> trace, List<Winner> recorded, long t0, long periodMs,
            int steps) {
        int n = trace.size();
        double[] course = new double[steps + 1];
        int averaged = 0;
        for (Winner w : recorded) {
            int k0 = index(w.firingTime(), t0, periodMs, n);
            if (k0 < 0 || k0 + steps >= n) {
                continue;
            }
            averaged++;
            for (int j = 0; j <= steps; j++) {
                course[j] += trace.get(k0 + j).value(MapKind.ATTENTIONAL, w.index());
            }
        }
        for (int j = 0; j <= steps; j++) {
            course[j] = averaged == 0 ? Double.NaN : course[j] / averaged;
        }
        return new Course(course, averaged);
    }

    /** @return the cycles with M &lt; 1 at a recorded winner in its inhibition period */
    private static int inhibitedCycles(List<ValidationSample> trace, List<Winner> recorded, long excEnd, long end) {
        int inhibited = 0;
        int from = 0; // recorded winners are in firing order: skip those whose course is over
        for (ValidationSample s : trace) {
            long t = s.tMs();
            while (from < recorded.size() && t - recorded.get(from).firingTime() > end) {
                from++;
            }
            for (int r = from; r < recorded.size() && recorded.get(r).firingTime() <= t; r++) {
                Winner w = recorded.get(r);
                long d = t - w.firingTime();
                if (d > excEnd && d <= end && s.value(MapKind.ATTENTIONAL, w.index()) < 1.0) {
                    inhibited++;
                    break;
                }
            }
        }
        return inhibited;
    }

    /** @return the sample index of time t, or −1 outside the trace */
    private static int index(long t, long t0, long periodMs, int n) {
        long d = t - t0;
        if (d < 0 || d % periodMs != 0 || d / periodMs >= n) {
            return -1;
        }
        return (int) (d / periodMs);
    }

    /** @return simulated seconds covered by the run */
    public double seconds() {
        return cycles * periodMs / 1000.0;
    }

    /** @return switches per simulated minute */
    public double switchesPerMinute() {
        return seconds() == 0 ? 0 : switches / (seconds() / 60.0);
    }

    /** @return mean simulated seconds the winner stays on one index: winning cycles per (switches + 1) */
    public double meanDwellSeconds() {
        return cyclesWithWinner == 0 ? 0 : cyclesWithWinner * periodMs / 1000.0 / (switches + 1);
    }

    /** @return how many indices won at least one cycle */
    public int distinctIndices() {
        return (int) Arrays.stream(winnerCycles).filter(c -> c > 0).count();
    }

    /** @return the share of cycles won by each index (of the cycles with a winner) */
    public double[] winnerShare() {
        double[] out = new double[winnerCycles.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = cyclesWithWinner == 0 ? 0 : (double) winnerCycles[i] / cyclesWithWinner;
        }
        return out;
    }

    /** @return of the cycles with a winner and the robot in view, the share whose winner points at it */
    public double atRobotShare() {
        return winnerAndRobotCycles == 0 ? 0 : (double) winnerAtRobotCycles / winnerAndRobotCycles;
    }

    /** @return cycles whose winner points at static scenery */
    public int staticWinnerCycles() {
        return cyclesWithWinner - winnerAtRobotCycles;
    }

    /** @return the greatest mean M[ξ] in the excitation window [pre, pre + exc] */
    public double excitationPeak() {
        return extreme(iorWindows[0], iorWindows[1], true, true);
    }

    /** @return the least mean M[ξ] in the inhibition window (pre + exc, pre + exc + inh] */
    public double inhibitionTrough() {
        return extreme(iorWindows[1], iorWindows[2], false, false);
    }

    /** @return the mean M[ξ] over Δ in [0, pre): before the course starts */
    public double preMean() {
        double s = 0;
        int k = 0;
        for (int j = 0; j < courseMean.length && j * periodMs < iorWindows[0]; j++) {
            s += courseMean[j];
            k++;
        }
        return k == 0 ? Double.NaN : s / k;
    }

    private double extreme(long from, long to, boolean inclusiveFrom, boolean max) {
        double best = Double.NaN;
        for (int j = 0; j < courseMean.length; j++) {
            long d = j * periodMs;
            boolean in = (inclusiveFrom ? d >= from : d > from) && d <= to;
            if (in && !Double.isNaN(courseMean[j])) {
                best = Double.isNaN(best) ? courseMean[j] : max ? Math.max(best, courseMean[j]) : Math.min(best, courseMean[j]);
            }
        }
        return best;
    }

    /** @return the metrics the validation design's criteria name (ThesisDesigns.validation) */
    public Map<String, Double> designMetrics() {
        Map<String, Double> m = new LinkedHashMap<>();
        m.put(METRIC_ALL_MAPS, cyclesWithAllMapsFraction);
        m.put(METRIC_PRODUCT_ERROR, salienceProductErrorMax);
        m.put(METRIC_INITIAL_M, initialDeviationMax);
        m.put(METRIC_DISTINCT, (double) distinctIndices());
        m.put(METRIC_INHIBITED, (double) inhibitedCycles);
        return m;
    }
}
